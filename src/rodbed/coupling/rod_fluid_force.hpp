// The gas force and torque on one rod from the local gas state (Model A, docs/model.md
// sections 8-10): drag on the superficial footing times a voidage factor, optional lift and
// pitching torque. The pressure-gradient force -V_p grad p is added by the coupler.
#pragma once

#include <array>

#include "rodbed/case/case.hpp"
#include "rodbed/coupling/drag_law.hpp"
#include "rodbed/coupling/lift_torque_models.hpp"
#include "rodbed/coupling/rotational_torque.hpp"
#include "rodbed/coupling/voidage_correction.hpp"

namespace rodbed {

struct RodFluidForce {
  Vec3 drag = Vec3::Zero();        // N, parallel to the slip u_f - v_p
  Vec3 lift = Vec3::Zero();        // N, normal to the slip
  Vec3 torque = Vec3::Zero();      // pitching torque, N m, world frame
  Vec3 rotational = Vec3::Zero();  // rotational resistance (set by the coupler), N m
  double drag_per_slip = 0;        // |F_d| / |u_r| (kg/s): the rod's implicit drag coefficient
  double reynolds = 0;             // Re_s = rho_f eps |u_r| d_e / mu_f
  double cos_theta = 1;            // |cos| of the incidence angle
  double drag_coefficient = 0;     // single-rod C_D at Re_s
  double voidage_factor = 1;       // G
};

// The inputs of RodFluidModel::evaluate for four rods.
struct FourRodInputs {
  std::array<Vec3, 4> slip, axis;
  std::array<double, 4> eps{};
  std::array<const DragShape*, 4> shape{};
};

struct RodFluidModel {
  DragLaw drag;
  VoidageCorrection voidage;
  LiftId lift = LiftId::off;
  TorqueId torque = TorqueId::off;
  RotationalTorqueId rotational_torque = RotationalTorqueId::off;
  LiftTorqueVoidage lift_torque_voidage = LiftTorqueVoidage::drag;
  double torque_factor = 1.0;
  double gas_density = 1.2;         // kg/m^3
  double gas_viscosity = 1.568e-5;  // Pa s
  // Voidage used in the closures is clamped here: overlapping rods or a rod wider than its cell
  // can push the grid value toward zero, where every correlation diverges.
  double min_voidage = 0.1;
  // Slip speed below which the drag is linearised (keeps drag_per_slip finite at zero slip).
  double min_slip = 1e-10;  // m/s

  static RodFluidModel from_case(const CouplingSpec& c, const GasSpec& g);

  // slip = u_f(x_p) - v_p (interstitial), axis = unit rod axis, eps = voidage at the rod.
  [[nodiscard]] RodFluidForce evaluate(const Vec3& slip, const Vec3& axis, double eps,
                                       const DragShape& s) const;
  // evaluate for four rods at once (rod_fluid_force_four.cpp): an AVX2 kernel where
  // has_four_rod_kernel() (drag alone, Hoelzer-Sommerfeld with a Di Felice correction; equal to
  // evaluate to rounding, test_rod_fluid_force_four.cpp), evaluate rod by rod otherwise.
  void evaluate_four(const FourRodInputs& in, std::array<RodFluidForce, 4>& out) const;
  [[nodiscard]] bool has_four_rod_kernel() const;
};

}  // namespace rodbed
