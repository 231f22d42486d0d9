#include "rodbed/dem/particles.hpp"

#include <algorithm>
#include <type_traits>
#include <utility>

#include "rodbed/dem/permute.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed {

RodShape RodShape::make(std::string name, double diameter, double total_length, double density) {
  const auto geo = Spherocylinder::from_total_length(diameter, total_length);
  RodShape s;
  s.name = std::move(name);
  s.radius = geo.radius;
  s.shaft_length = geo.shaft_length;
  s.density = density;
  s.volume = geo.volume();
  s.mass = s.volume * density;
  s.axial_inertia = geo.axial_inertia(density);
  s.transverse_inertia = geo.transverse_inertia(density);
  return s;
}

std::size_t ParticleStore::add_zero() {
  visit_fields([](const char*, auto& field, unsigned) {
    field.push_back(FieldValue<typename std::decay_t<decltype(field)>::value_type>::zero());
  });
  return size() - 1;
}

std::size_t ParticleStore::add(std::int64_t gid, std::int32_t shape_index, const Vec3& pos,
                               const Quat& q, const Vec3& vel, const Vec3& w) {
  const std::size_t i = add_zero();
  id[i] = gid;
  shape[i] = shape_index;
  position[i] = pos;
  orientation[i] = q.normalized();
  axis[i] = q.normalized() * Vec3::UnitY();
  velocity[i] = vel;
  omega[i] = w;
  n_owned = size();
  return i;
}

void ParticleStore::clear() {
  visit_fields([](const char*, auto& field, unsigned) { field.clear(); });
  n_owned = 0;
}

void ParticleStore::reserve(std::size_t n) {
  visit_fields([n](const char*, auto& field, unsigned) { field.reserve(n); });
}

void ParticleStore::permute(const std::vector<std::uint32_t>& order) {
  visit_fields([&order](const char*, auto& field, unsigned) { permute_by_gather(field, order); });
}

void ParticleStore::swap_rods(std::size_t i, std::size_t j) {
  visit_fields([i, j](const char*, auto& field, unsigned) { std::swap(field[i], field[j]); });
}

void ParticleStore::truncate(std::size_t n) {
  visit_fields([n](const char*, auto& field, unsigned) { field.resize(n); });
  n_owned = std::min(n_owned, n);
}

}  // namespace rodbed
