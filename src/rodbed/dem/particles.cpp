#include "rodbed/dem/particles.hpp"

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

std::size_t ParticleStore::add(std::int64_t gid, std::int32_t shape_index, const Vec3& pos,
                               const Quat& q, const Vec3& vel, const Vec3& w) {
  id.push_back(gid);
  shape.push_back(shape_index);
  position.push_back(pos);
  orientation.push_back(q.normalized());
  axis.push_back(q.normalized() * Vec3::UnitY());
  velocity.push_back(vel);
  omega.push_back(w);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  fluid_force.push_back(Vec3::Zero());
  fluid_torque.push_back(Vec3::Zero());
  n_owned = id.size();
  return id.size() - 1;
}

void ParticleStore::clear() {
  id.clear();
  shape.clear();
  position.clear();
  orientation.clear();
  axis.clear();
  velocity.clear();
  omega.clear();
  force.clear();
  torque.clear();
  fluid_force.clear();
  fluid_torque.clear();
  n_owned = 0;
}

void ParticleStore::reserve(std::size_t n) {
  id.reserve(n);
  shape.reserve(n);
  position.reserve(n);
  orientation.reserve(n);
  axis.reserve(n);
  velocity.reserve(n);
  omega.reserve(n);
  force.reserve(n);
  torque.reserve(n);
  fluid_force.reserve(n);
  fluid_torque.reserve(n);
}

void ParticleStore::permute(const std::vector<std::uint32_t>& order) {
  // A member added to the store changes its size: add it below, then update the count.
  static_assert(sizeof(ParticleStore) == sizeof(std::vector<RodShape>) +
                                             11 * sizeof(std::vector<Vec3>) + sizeof(std::size_t),
                "ParticleStore::permute must move every per-rod array");
  permute_by_gather(id, order);
  permute_by_gather(shape, order);
  permute_by_gather(position, order);
  permute_by_gather(orientation, order);
  permute_by_gather(axis, order);
  permute_by_gather(velocity, order);
  permute_by_gather(omega, order);
  permute_by_gather(force, order);
  permute_by_gather(torque, order);
  permute_by_gather(fluid_force, order);
  permute_by_gather(fluid_torque, order);
}

}  // namespace rodbed
