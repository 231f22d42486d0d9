// The particle store: rods as a structure of arrays with stable global IDs, and the shape table
// they index into. Owned rods occupy [0, n_owned); ghosts (periodic images, MPI neighbours)
// follow, so every consumer loops over owned rods and reads ghosts as neighbours only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rodbed/core/types.hpp"

namespace rodbed {

// A rod species: a spherocylinder of radius R and shaft length L (cap centres at +-L/2 along
// the body y axis). A sphere has L = 0.
struct RodShape {
  std::string name;
  double radius = 0;
  double shaft_length = 0;
  double density = 0;
  double volume = 0;
  double mass = 0;
  double axial_inertia = 0;       // about the rod axis (body y)
  double transverse_inertia = 0;  // about body x and z
  [[nodiscard]] double half_shaft() const { return 0.5 * shaft_length; }
  [[nodiscard]] double total_length() const { return shaft_length + 2.0 * radius; }
  static RodShape make(std::string name, double diameter, double total_length, double density);
};

struct ParticleStore {
  std::vector<RodShape> shapes;

  std::vector<std::int64_t> id;     // stable global ID
  std::vector<std::int32_t> shape;  // index into shapes
  std::vector<Vec3> position;       // centre of mass (m)
  std::vector<Quat> orientation;    // body -> world rotation
  std::vector<Vec3> axis;           // unit rod axis in the world frame = R(q) e_y
  std::vector<Vec3> velocity;       // m/s
  std::vector<Vec3> omega;          // angular velocity, world frame (rad/s)
  std::vector<Vec3> force;          // total force of the current step (N)
  std::vector<Vec3> torque;         // total torque of the current step, world frame (N m)
  std::vector<Vec3> fluid_force;    // gas force, held fixed over DEM sub-steps (N)
  std::vector<Vec3> fluid_torque;   // gas torque, world frame (N m)

  std::size_t n_owned = 0;

  [[nodiscard]] std::size_t size() const { return id.size(); }
  // Appends an owned rod (ghosts must be cleared first); returns its index.
  std::size_t add(std::int64_t gid, std::int32_t shape_index, const Vec3& pos, const Quat& q,
                  const Vec3& vel = Vec3::Zero(), const Vec3& w = Vec3::Zero());
  void clear();
  void reserve(std::size_t n);
  // Rods in a new order: the rod at index k becomes the one at order[k] (a permutation of
  // [0, size()); owned rods must stay in front). IDs move with their rods. Every per-rod array
  // of the store is permuted here: a new one must be added.
  void permute(const std::vector<std::uint32_t>& order);
  // Recomputes axis[i] from orientation[i].
  void update_axis(std::size_t i) { axis[i] = orientation[i] * Vec3::UnitY(); }
};

}  // namespace rodbed
