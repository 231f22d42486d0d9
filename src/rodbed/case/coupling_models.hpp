// The gas-rod coupling models a case may choose (coupling.drag, coupling.voidage, ...): one
// registry per kind, each name written once. The schema takes its choice lists from these
// tables; coupling/ binds an implementation to every enumerator (tests/unit/coupling checks
// that each registered name has one).
#pragma once

#include "rodbed/core/model_registry.hpp"

namespace rodbed {

enum class DragLawId { hoelzer_sommerfeld, sanjeevi };
// Which logarithm a correlation's exponent uses (the seed prints ln where the originals may
// mean log10; both are selectable).
enum class LogBase { ln, log10 };
enum class VoidageId { di_felice_ergun, di_felice, tang, tenneti, none };
enum class VoidageScaling { consistent, literal };
enum class LiftId { off, anisotropic_drag, zastawny };
enum class TorqueId { off, zastawny };
enum class RotationalTorqueId { off, stokes, stokes_dennis };
// Whether lift and torque carry the drag's superficial dynamic pressure and voidage factor
// (drag) or the isolated-rod values at the interstitial slip (none).
enum class LiftTorqueVoidage { drag, none };

ModelTable<DragLawId> drag_laws();                     // coupling.drag
ModelTable<LogBase> log_bases();                       // coupling.hoelzer_log, di_felice_log
ModelTable<VoidageId> voidage_corrections();           // coupling.voidage
ModelTable<VoidageScaling> voidage_scalings();         // coupling.voidage_scaling
ModelTable<LiftId> lift_models();                      // coupling.lift
ModelTable<TorqueId> torque_models();                  // coupling.torque
ModelTable<RotationalTorqueId> rotational_torques();   // coupling.rotational_torque
ModelTable<LiftTorqueVoidage> lift_torque_voidages();  // coupling.lift_torque_voidage

}  // namespace rodbed
