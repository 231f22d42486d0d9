// One rod, or one contact record, to bytes and back: every field of the particle store marked
// kTravels (rod_fields.hpp) and every field of a contact record (contact_record.hpp), in the
// lists' order, as their FieldValue scalars. What MPI migration sends; derived from the lists,
// so a new field travels without a change here.
#pragma once

#include <type_traits>

#include "rodbed/core/byte_buffer.hpp"
#include "rodbed/dem/contact_record.hpp"
#include "rodbed/dem/particles.hpp"

namespace rodbed {

namespace detail {

template <class T>
void put_value(ByteBuffer& out, const T& value) {
  using Value = FieldValue<T>;
  typename Value::Scalar scalars[Value::kScalars];
  Value::to_scalars(value, scalars);
  for (const auto s : scalars) out.put(s);
}

template <class T>
T get_value(ByteBuffer& in) {
  using Value = FieldValue<T>;
  typename Value::Scalar scalars[Value::kScalars];
  for (auto& s : scalars) s = in.get<typename Value::Scalar>();
  return Value::from_scalars(scalars);
}

}  // namespace detail

// Appends rod I of P: the fields whose uses include USE (kTravels for a migrating rod, kGhost
// for a ghost copy).
inline void pack_rod(const ParticleStore& p, std::size_t i, ByteBuffer& out,
                     unsigned use = kTravels) {
  p.visit_fields([&](const char*, const auto& field, unsigned uses) {
    if ((uses & use) != 0) detail::put_value(out, field[i]);
  });
}

// The bytes pack_rod writes per rod for USE (a ghost refresh: kGhost), from the field list.
inline std::size_t packed_rod_bytes(unsigned use) {
  std::size_t bytes = 0;
  const ParticleStore none;
  none.visit_fields([&](const char*, const auto& field, unsigned uses) {
    using Value = FieldValue<typename std::decay_t<decltype(field)>::value_type>;
    if ((uses & use) != 0) bytes += Value::kScalars * sizeof(typename Value::Scalar);
  });
  return bytes;
}

// Appends to P the rod that pack_rod wrote with the same USE (fields not sent are zero); returns
// its index. n_owned is left to the caller.
inline std::size_t unpack_rod(ByteBuffer& in, ParticleStore& p, unsigned use = kTravels) {
  const std::size_t i = p.add_zero();
  p.visit_fields([&](const char*, auto& field, unsigned uses) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    if ((uses & use) != 0) field[i] = detail::get_value<T>(in);
  });
  return i;
}

inline void pack_contact(const ContactRecord& c, ByteBuffer& out) {
  ContactRecord::visit_members(
      [&](const char*, auto member) { detail::put_value(out, c.*member); });
}

inline ContactRecord unpack_contact(ByteBuffer& in) {
  ContactRecord c;
  ContactRecord::visit_members([&](const char*, auto member) {
    using T = std::decay_t<decltype(ContactRecord{}.*member)>;
    c.*member = detail::get_value<T>(in);
  });
  return c;
}

}  // namespace rodbed
