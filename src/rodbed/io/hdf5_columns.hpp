// One field of the particle store or of the contact records as one HDF5 dataset: {rows} for a
// one-scalar type, {rows, scalars} otherwise (field_value.hpp), bit for bit.
#pragma once

#include <string>
#include <vector>

#include "rodbed/dem/field_value.hpp"
#include "rodbed/io/hdf5_handles.hpp"

namespace rodbed::h5 {

template <class Scalar>
std::vector<Scalar> read_scalars(const File& f, const std::string& path, std::size_t columns) {
  if constexpr (std::is_same_v<Scalar, double>) {
    return read_doubles(f, path, columns);
  } else if constexpr (std::is_same_v<Scalar, std::int64_t>) {
    return read_int64(f, path, columns);
  } else {
    static_assert(std::is_same_v<Scalar, std::int32_t>, "no HDF5 reader for this scalar type");
    return read_int32(f, path, columns);
  }
}

template <class T>
void write_field(const File& f, const std::string& path, const std::vector<T>& values) {
  using Value = FieldValue<T>;
  std::vector<typename Value::Scalar> scalars(Value::kScalars * values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    Value::to_scalars(values[i], &scalars[Value::kScalars * i]);
  write(f, path, scalars, Value::kScalars);
}

template <class T>
std::vector<T> read_field(const File& f, const std::string& path) {
  using Value = FieldValue<T>;
  const auto scalars = read_scalars<typename Value::Scalar>(f, path, Value::kScalars);
  std::vector<T> values(scalars.size() / Value::kScalars);
  for (std::size_t i = 0; i < values.size(); ++i)
    values[i] = Value::from_scalars(&scalars[Value::kScalars * i]);
  return values;
}

}  // namespace rodbed::h5
