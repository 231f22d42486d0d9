// Every coupling model the case file may name (case/coupling_models.hpp) has an implementation
// here, and the implementations know no enumerator past the registered ones.
#include <gtest/gtest.h>

#include <cmath>

#include "rodbed/case/coupling_presets.hpp"
#include "rodbed/coupling/drag_law.hpp"
#include "rodbed/coupling/rod_fluid_force.hpp"
#include "rodbed/coupling/voidage_correction.hpp"

namespace rodbed {
namespace {

const DragShape kRod = DragShape::of_rod(0.75e-3, 4.5e-3);

template <class Id>
Id past_the_table(ModelTable<Id> table) {
  return static_cast<Id>(table.size());
}

TEST(ModelBindings, EveryDragLawIsImplemented) {
  for (const auto& e : drag_laws()) {
    const DragLaw law{e.id, LogBase::ln};
    const double cd = law.coefficient(100, 0.6, 0.8, kRod);
    EXPECT_TRUE(std::isfinite(cd) && cd > 0) << e.name << ": C_D = " << cd;
  }
  const DragLaw unbound{past_the_table(drag_laws()), LogBase::ln};
  EXPECT_TRUE(std::isnan(unbound.coefficient(100, 0.6, 0.8, kRod)));
}

TEST(ModelBindings, EveryVoidageCorrectionIsImplemented) {
  for (const auto& scaling : voidage_scalings()) {
    for (const auto& e : voidage_corrections()) {
      const VoidageCorrection g{e.id, LogBase::log10, scaling.id};
      const double f = g.factor(0.5, 100, 1.0, kRod.sphericity);
      EXPECT_TRUE(std::isfinite(f) && f > 0) << e.name << " " << scaling.name << ": G = " << f;
    }
  }
  const VoidageCorrection unbound{past_the_table(voidage_corrections()), LogBase::log10,
                                  VoidageScaling::consistent};
  EXPECT_TRUE(std::isnan(unbound.factor(0.5, 100, 1.0, kRod.sphericity)));
}

// A rod tilted against the slip, where every lift and torque model gives a force.
RodFluidForce tilted(const RodFluidModel& m) {
  return m.evaluate(Vec3(0, 0, 1.0), Vec3(1, 0, 1).normalized(), 0.6, kRod);
}

TEST(ModelBindings, EveryLiftAndTorqueModelButOffActs) {
  RodFluidModel m;
  for (const auto& e : lift_models()) {
    m.lift = e.id;
    const double lift = tilted(m).lift.norm();
    EXPECT_TRUE(std::isfinite(lift)) << e.name;
    EXPECT_EQ(lift > 0, e.id != LiftId::off) << e.name << ": |F_L| = " << lift;
  }
  m.lift = LiftId::off;
  for (const auto& e : torque_models()) {
    m.torque = e.id;
    const double torque = tilted(m).torque.norm();
    EXPECT_TRUE(std::isfinite(torque)) << e.name;
    EXPECT_EQ(torque > 0, e.id != TorqueId::off) << e.name << ": |T| = " << torque;
  }
}

TEST(ModelBindings, EveryRotationalTorqueButOffActs) {
  const auto r = RotationalResistance::of_rod(0.75e-3, 4.5e-3, 1.568e-5);
  for (const auto& e : rotational_torques()) {
    const Vec3 t = rotational_torque(e.id, Vec3(0, 50.0, 0), Vec3::UnitZ(), r, 1.2, 1.568e-5);
    EXPECT_TRUE(std::isfinite(t.norm())) << e.name;
    EXPECT_EQ(t.norm() > 0, e.id != RotationalTorqueId::off) << e.name;
  }
}

// Every registered name builds the rod's gas model from the case keys.
TEST(ModelBindings, EveryRegisteredNameBuildsTheRodModel) {
  const GasSpec gas;
  for (const CouplingPreset& p : coupling_presets()) {
    CouplingSpec c;
    c.drag = model_name(drag_laws(), p.drag);
    c.voidage = model_name(voidage_corrections(), p.voidage);
    const RodFluidModel m = RodFluidModel::from_case(c, gas);
    EXPECT_EQ(m.drag.id, p.drag) << p.name;
    EXPECT_EQ(m.voidage.id, p.voidage) << p.name;
  }
  for (const auto& e : lift_torque_voidages()) {
    CouplingSpec c;
    c.lift_torque_voidage = e.name;
    EXPECT_EQ(RodFluidModel::from_case(c, gas).lift_torque_voidage, e.id);
  }
  for (const auto& e : rotational_torques()) {
    CouplingSpec c;
    c.rotational_torque = e.name;
    EXPECT_EQ(RodFluidModel::from_case(c, gas).rotational_torque, e.id);
  }
}

}  // namespace
}  // namespace rodbed
