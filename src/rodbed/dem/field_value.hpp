// How one value of a particle or contact field is stored as scalars: its scalar type, how many
// scalars it has, its zero, and the conversion both ways. The field lists (rod_fields.hpp,
// contact_record.hpp) are written in these types; checkpoint columns and the byte packing of a
// migrating rod are derived from this, so a field of a new type needs one specialisation here.
#pragma once

#include <cstdint>

#include "rodbed/core/types.hpp"

namespace rodbed {

template <class T>
struct FieldValue;

// A value that is its own single scalar.
template <class T>
struct ScalarFieldValue {
  using Scalar = T;
  static constexpr std::size_t kScalars = 1;
  static T zero() { return T{0}; }
  static void to_scalars(T v, Scalar* out) { out[0] = v; }
  static T from_scalars(const Scalar* in) { return in[0]; }
};

template <>
struct FieldValue<std::int64_t> : ScalarFieldValue<std::int64_t> {};
template <>
struct FieldValue<std::int32_t> : ScalarFieldValue<std::int32_t> {};
template <>
struct FieldValue<double> : ScalarFieldValue<double> {};

template <>
struct FieldValue<Vec3> {
  using Scalar = double;
  static constexpr std::size_t kScalars = 3;
  static Vec3 zero() { return Vec3::Zero(); }
  static void to_scalars(const Vec3& v, Scalar* out) {
    out[0] = v.x();
    out[1] = v.y();
    out[2] = v.z();
  }
  static Vec3 from_scalars(const Scalar* in) { return {in[0], in[1], in[2]}; }
};

// Stored w, x, y, z; read back as stored (not normalised), so bit for bit.
template <>
struct FieldValue<Quat> {
  using Scalar = double;
  static constexpr std::size_t kScalars = 4;
  static Quat zero() { return Quat::Identity(); }
  static void to_scalars(const Quat& q, Scalar* out) {
    out[0] = q.w();
    out[1] = q.x();
    out[2] = q.y();
    out[3] = q.z();
  }
  static Quat from_scalars(const Scalar* in) { return {in[0], in[1], in[2], in[3]}; }
};

// What a field of the particle store is for (rod_fields.hpp). A rod that moves to another
// process carries its kTravels fields; a ghost copy of a neighbour's rod carries its kGhost
// fields; a checkpoint holds the kCheckpointed ones.
enum FieldUse : unsigned {
  kTravels = 1U,
  kGhost = 2U,
  kCheckpointed = 4U,
};

}  // namespace rodbed
