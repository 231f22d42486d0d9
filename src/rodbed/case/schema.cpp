#include "rodbed/case/schema.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "rodbed/case/contact_models.hpp"
#include "rodbed/case/coupling_models.hpp"
#include "rodbed/case/coupling_presets.hpp"
#include "rodbed/case/gas_models.hpp"

namespace rodbed {

bool KeyRange::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (min && (min_open ? v <= *min : v < *min)) return false;
  if (max && (max_open ? v >= *max : v > *max)) return false;
  return true;
}

std::string KeyRange::describe() const {
  if (!min && !max) return "any finite value";
  std::string lo = min ? fmt::format("{}{:g}", min_open ? "(" : "[", *min) : "(-inf";
  std::string hi = max ? fmt::format("{:g}{}", *max, max_open ? ")" : "]") : "inf)";
  return lo + ", " + hi;
}

std::string format_value(const CaseValue& v) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(double d) const { return fmt::format("{:.10g}", d); }
    std::string operator()(const std::string& s) const { return s.empty() ? "\"\"" : s; }
    std::string operator()(const Vec3& x) const {
      return fmt::format("[{:.10g}, {:.10g}, {:.10g}]", x[0], x[1], x[2]);
    }
    std::string operator()(const Int3& x) const {
      return fmt::format("[{}, {}, {}]", x[0], x[1], x[2]);
    }
  };
  return std::visit(Visitor{}, v);
}

namespace {

// Helpers that turn a member expression into a setter/getter pair.
#define RB_FIELD(T, expr)                                              \
  [](Case& c, [[maybe_unused]] std::size_t i, const CaseValue& v) {    \
    (expr) = static_cast<decltype(expr)>(std::get<T>(v));              \
  },                                                                   \
      [](const Case& c, [[maybe_unused]] std::size_t i) -> CaseValue { \
        return static_cast<T>(expr);                                   \
      }

KeyRange any() {
  return {};
}
KeyRange positive() {
  return {0.0, std::nullopt, true, false};
}
KeyRange non_negative() {
  return {0.0, std::nullopt, false, false};
}
KeyRange closed(double a, double b) {
  return {a, b, false, false};
}
KeyRange open_closed(double a, double b) {
  return {a, b, true, false};
}

KeyDef key(std::string path, KeyKind kind, std::string unit, CaseValue def, KeyRange range,
           std::string doc, std::function<void(Case&, std::size_t, const CaseValue&)> set,
           std::function<CaseValue(const Case&, std::size_t)> get,
           std::vector<std::string> choices = {}, std::string list = {}) {
  KeyDef k;
  k.list = std::move(list);
  k.path = std::move(path);
  k.kind = kind;
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  k.default_value = std::move(def);
  k.range = range;
  k.choices = std::move(choices);
  k.set = std::move(set);
  k.get = std::move(get);
  return k;
}

// The doc line of a choice key: what the key selects, then every registered name with its
// description, so that the names and their meaning are written only in the registry.
template <class Id>
std::string described(const std::string& doc, ModelTable<Id> table) {
  std::string list;
  for (const auto& e : table)
    list += fmt::format("{}`{}`: {}", list.empty() ? "" : "; ", e.name, e.description);
  return doc + " " + list + ".";
}

std::vector<KeyDef> build_schema() {
  using K = KeyKind;
  const Case d;  // defaults come from the struct initialisers
  const ParticleSpec dp;
  std::vector<KeyDef> s;
  auto add = [&s](KeyDef k) { s.push_back(std::move(k)); };

  add(key("name", K::String, "-", d.name, any(), "Name of the case, used in output.",
          RB_FIELD(std::string, c.name)));
  add(key("seed", K::Int, "-", static_cast<long long>(d.seed), closed(0, 9.2e18),
          "Random seed (packing positions and orientations).", RB_FIELD(long long, c.seed)));
  add(key("threads", K::Int, "-", static_cast<long long>(d.threads), closed(0, 1024),
          "OpenMP threads; 0 uses OMP_NUM_THREADS or all cores.", RB_FIELD(long long, c.threads)));
  add(key("domain.size", K::Vector3, "m", d.domain, positive(),
          "Box [width x, depth y, height z]; the origin is a bottom corner, gas flows along +z.",
          RB_FIELD(Vec3, c.domain)));
  add(key("gravity", K::Vector3, "m/s^2", d.gravity, any(), "Gravitational acceleration.",
          RB_FIELD(Vec3, c.gravity)));
  add(key("initial_state", K::String, "-", d.initial_state, any(),
          "Checkpoint (.h5) to start from; empty: pack the bed first (run) or start empty.",
          RB_FIELD(std::string, c.initial_state)));

  // particles[] -- one entry per rod species
  const std::string P = "particles";
  add(key("name", K::String, "-", dp.name, any(), "Species name.",
          RB_FIELD(std::string, c.particles[i].name), {}, P));
  add(key("count", K::Int, "-", dp.count, closed(0, 1e8), "Number of rods of this species.",
          RB_FIELD(long long, c.particles[i].count), {}, P));
  add(key("diameter", K::Double, "m", dp.diameter, positive(), "Rod (and cap) diameter d_p.",
          RB_FIELD(double, c.particles[i].diameter), {}, P));
  add(key("length", K::Double, "m", dp.length, positive(),
          "Total tip-to-tip length L_p (>= diameter; equal to it for a sphere).",
          RB_FIELD(double, c.particles[i].length), {}, P));
  add(key("density", K::Double, "kg/m^3", dp.density, positive(), "Solid density.",
          RB_FIELD(double, c.particles[i].density), {}, P));

  add(key("contact.model", K::Choice, "-", d.contact.model, any(),
          described("Contact law.", contact_models()), RB_FIELD(std::string, c.contact.model),
          model_names(contact_models())));
  add(key("contact.stiffness_normal", K::Double, "N/m", d.contact.stiffness_normal, positive(),
          "Normal spring constant k_n.", RB_FIELD(double, c.contact.stiffness_normal)));
  add(key("contact.restitution_normal", K::Double, "-", d.contact.restitution_normal,
          open_closed(0, 1), "Normal coefficient of restitution e_n (sets the dashpot).",
          RB_FIELD(double, c.contact.restitution_normal)));
  add(key("contact.restitution_tangential", K::Double, "-", d.contact.restitution_tangential,
          open_closed(0, 1), "Tangential restitution e_t (sets k_t and the tangential dashpot).",
          RB_FIELD(double, c.contact.restitution_tangential)));
  add(key("contact.friction_particle", K::Double, "-", d.contact.friction_particle, closed(0, 10),
          "Coulomb friction coefficient, particle-particle.",
          RB_FIELD(double, c.contact.friction_particle)));
  add(key("contact.friction_wall", K::Double, "-", d.contact.friction_wall, closed(0, 10),
          "Coulomb friction coefficient, particle-wall.",
          RB_FIELD(double, c.contact.friction_wall)));
  add(key("contact.rolling_friction_particle", K::Double, "-", d.contact.rolling_friction_particle,
          closed(0, 1), "Rolling friction coefficient, particle-particle.",
          RB_FIELD(double, c.contact.rolling_friction_particle)));
  add(key("contact.rolling_friction_wall", K::Double, "-", d.contact.rolling_friction_wall,
          closed(0, 1), "Rolling friction coefficient, particle-wall.",
          RB_FIELD(double, c.contact.rolling_friction_wall)));
  add(key("contact.tangential_lever", K::Choice, "-", d.contact.tangential_lever, any(),
          described("Lever arm l that fixes the constant k_t.", tangential_levers()),
          RB_FIELD(std::string, c.contact.tangential_lever), model_names(tangential_levers())));
  add(key("contact.clip_normal_force", K::Bool, "-", d.contact.clip_normal_force, any(),
          "Clip the normal force at zero (no attraction); raises the effective restitution.",
          RB_FIELD(bool, c.contact.clip_normal_force)));
  add(key("contact.flat_wall_damping", K::Choice, "-", d.contact.flat_wall_damping, any(),
          described("Damping when both ends of a rod touch one wall.", flat_wall_dampings()),
          RB_FIELD(std::string, c.contact.flat_wall_damping), model_names(flat_wall_dampings())));

  add(key("walls.box", K::Bool, "-", d.walls.box, any(),
          "Particle walls on the six faces of the domain box.", RB_FIELD(bool, c.walls.box)));
  const std::string W = "walls.planes";
  add(key("point", K::Vector3, "m", Vec3(Vec3::Zero()), any(), "A point on the extra plane.",
          RB_FIELD(Vec3, c.walls.planes[i].point), {}, W));
  add(key("normal", K::Vector3, "-", Vec3(Vec3::UnitZ()), any(),
          "Normal of the extra plane, pointing into the particle region (normalised on load).",
          RB_FIELD(Vec3, c.walls.planes[i].normal), {}, W));

  add(key("neighbour.skin", K::Double, "m", d.neighbour.skin, non_negative(),
          "Neighbour-list skin; the list is rebuilt when a cap centre has moved half of it.",
          RB_FIELD(double, c.neighbour.skin)));
  add(key("neighbour.rebalance_above", K::Double, "-", d.neighbour.rebalance_above,
          closed(1.0, 1e6),
          "Over several processes (mpirun): at a neighbour-list rebuild the bed is cut afresh "
          "when the busiest process's DEM cost (rods + 0.75 x contacts) exceeds the mean by "
          "this factor (1.1: by 10 %); a large value keeps the first cut.",
          RB_FIELD(double, c.neighbour.rebalance_above)));

  add(key("gas.enabled", K::Bool, "-", d.gas.enabled, any(), "Solve the gas phase.",
          RB_FIELD(bool, c.gas.enabled)));
  add(key("gas.density", K::Double, "kg/m^3", d.gas.density, positive(), "Gas density rho_f.",
          RB_FIELD(double, c.gas.density)));
  add(key("gas.viscosity", K::Double, "Pa s", d.gas.viscosity, positive(),
          "Dynamic viscosity mu_f.", RB_FIELD(double, c.gas.viscosity)));
  add(key("gas.inlet_velocity", K::Double, "m/s", d.gas.inlet_velocity, closed(0, 100),
          "Superficial gas velocity U0 at the inlet (eps u_z = U0).",
          RB_FIELD(double, c.gas.inlet_velocity)));
  add(key("gas.cells", K::Integer3, "-", d.gas.cells, closed(1, 4096), "CFD cells along x, y, z.",
          RB_FIELD(Int3, c.gas.cells)));
  add(key("gas.cell_size", K::Vector3, "m", d.gas.cell_size, non_negative(),
          "Alternative to gas.cells: cell edge lengths; must tile domain.size. 0 = use cells.",
          RB_FIELD(Vec3, c.gas.cell_size)));
  add(key("gas.wall_condition", K::Choice, "-", d.gas.wall_condition, any(),
          described("Gas boundary condition on the four side walls.", wall_conditions()),
          RB_FIELD(std::string, c.gas.wall_condition), model_names(wall_conditions())));
  add(key("gas.outlet_pressure", K::Double, "Pa", d.gas.outlet_pressure, any(),
          "Fixed reference pressure at the outlet (top).",
          RB_FIELD(double, c.gas.outlet_pressure)));
  add(key("gas.pressure_corrections", K::Int, "-",
          static_cast<long long>(d.gas.pressure_corrections), closed(1, 20),
          "PISO pressure corrections per gas step.",
          RB_FIELD(long long, c.gas.pressure_corrections)));
  add(key("gas.gravity", K::Bool, "-", d.gas.gravity, any(),
          "Include eps rho_f g in the gas momentum equation (buoyancy then comes from grad p).",
          RB_FIELD(bool, c.gas.gravity)));
  add(key("gas.pressure_solver", K::Choice, "-", d.gas.pressure_solver, any(),
          described("Pressure equation solver.", pressure_methods()),
          RB_FIELD(std::string, c.gas.pressure_solver), model_names(pressure_methods())));
  add(key("gas.over_processes", K::Choice, "-", d.gas.over_processes, any(),
          described("How the gas is spread over the processes of a run under mpirun (one process "
                    "always solves the whole grid).",
                    gas_spreads()),
          RB_FIELD(std::string, c.gas.over_processes), model_names(gas_spreads())));
  add(key("gas.solver_tolerance", K::Double, "-", d.gas.solver_tolerance, open_closed(0, 1e-2),
          "Relative residual tolerance of the pressure solver.",
          RB_FIELD(double, c.gas.solver_tolerance)));
  add(key("gas.momentum_tolerance", K::Double, "-", d.gas.momentum_tolerance, open_closed(0, 1e-2),
          "Relative residual at which the Gauss-Seidel sweeps of the momentum predictor stop "
          "(checked after every second sweep). The default leaves an error in the predicted "
          "velocity of about 1e-5 of its size, which the pressure correction does not carry into "
          "the mass balance.",
          RB_FIELD(double, c.gas.momentum_tolerance)));
  add(key("gas.solver_max_iterations", K::Int, "-",
          static_cast<long long>(d.gas.solver_max_iterations), closed(1, 100000),
          "Iteration limit of the pressure solver (a run that hits it stops).",
          RB_FIELD(long long, c.gas.solver_max_iterations)));
  add(key("gas.max_cfl", K::Double, "-", d.gas.max_cfl, open_closed(0, 5),
          "Largest Courant number allowed; a run that exceeds it stops with a checkpoint.",
          RB_FIELD(double, c.gas.max_cfl)));

  add(key("coupling.enabled", K::Bool, "-", d.coupling.enabled, any(),
          "Exchange momentum between gas and rods.", RB_FIELD(bool, c.coupling.enabled)));
  add(key("coupling.preset", K::Choice, "-", d.coupling.preset, any(),
          fmt::format("The paper's drag combinations: {}; {} = use coupling.drag/voidage.",
                      describe_coupling_presets(), kCustomPreset),
          RB_FIELD(std::string, c.coupling.preset), coupling_preset_names()));
  add(key(
      "coupling.drag", K::Choice, "-", d.coupling.drag, any(),
      described("Single-rod drag law (set by the preset unless preset is custom).", drag_laws()),
      RB_FIELD(std::string, c.coupling.drag), model_names(drag_laws())));
  add(key("coupling.voidage", K::Choice, "-", d.coupling.voidage, any(),
          described("Voidage correction G(eps, Re_s) (set by the preset unless preset is custom).",
                    voidage_corrections()),
          RB_FIELD(std::string, c.coupling.voidage), model_names(voidage_corrections())));
  add(key("coupling.di_felice_log", K::Choice, "-", d.coupling.di_felice_log, any(),
          described("Logarithm in Di Felice's exponent (decadic in Di Felice 1994, natural as "
                    "printed in the seed).",
                    log_bases()),
          RB_FIELD(std::string, c.coupling.di_felice_log), model_names(log_bases())));
  add(key("coupling.hoelzer_log", K::Choice, "-", d.coupling.hoelzer_log, any(),
          described("Logarithm in the Newton term of Hoelzer-Sommerfeld.", log_bases()),
          RB_FIELD(std::string, c.coupling.hoelzer_log), model_names(log_bases())));
  add(key("coupling.voidage_scaling", K::Choice, "-", d.coupling.voidage_scaling, any(),
          described("Tang/Tenneti normalisation.", voidage_scalings()),
          RB_FIELD(std::string, c.coupling.voidage_scaling), model_names(voidage_scalings())));
  add(key("coupling.lift", K::Choice, "-", d.coupling.lift, any(),
          described("Hydrodynamic lift.", lift_models()), RB_FIELD(std::string, c.coupling.lift),
          model_names(lift_models())));
  add(key("coupling.torque", K::Choice, "-", d.coupling.torque, any(),
          described("Hydrodynamic pitching torque.", torque_models()),
          RB_FIELD(std::string, c.coupling.torque), model_names(torque_models())));
  add(key("coupling.rotational_torque", K::Choice, "-", d.coupling.rotational_torque, any(),
          described("Rotational resistance torque against the rod's rotation relative to the "
                    "gas (half its vorticity).",
                    rotational_torques()),
          RB_FIELD(std::string, c.coupling.rotational_torque), model_names(rotational_torques())));
  add(key("coupling.torque_factor", K::Double, "-", d.coupling.torque_factor, closed(0, 100),
          "Multiplier k_T on the pitching torque.", RB_FIELD(double, c.coupling.torque_factor)));
  add(key("coupling.lift_torque_voidage", K::Choice, "-", d.coupling.lift_torque_voidage, any(),
          described("Voidage factor on lift and torque.", lift_torque_voidages()),
          RB_FIELD(std::string, c.coupling.lift_torque_voidage),
          model_names(lift_torque_voidages())));
  add(key("coupling.pressure_gradient_force", K::Bool, "-", d.coupling.pressure_gradient_force,
          any(), "Apply -V_p grad p to the rods (Model A).",
          RB_FIELD(bool, c.coupling.pressure_gradient_force)));
  add(key("coupling.max_exchange_coefficient", K::Double, "kg/(m^3 s)",
          d.coupling.max_exchange_coefficient, positive(),
          "Cap on the implicit momentum-exchange coefficient K_sl of a cell.",
          RB_FIELD(double, c.coupling.max_exchange_coefficient)));
  add(key("coupling.allow_shape_mismatch", K::Bool, "-", d.coupling.allow_shape_mismatch, any(),
          fmt::format("Apply {} drag / {} lift (fitted for aspect ratio 4) and {} lift / torque "
                      "(aspect ratio 2.5) to rods more than 10 % off that aspect ratio, with a "
                      "warning; false: such a case is refused.",
                      model_name(drag_laws(), DragLawId::sanjeevi),
                      model_name(lift_models(), LiftId::anisotropic_drag),
                      model_name(lift_models(), LiftId::zastawny)),
          RB_FIELD(bool, c.coupling.allow_shape_mismatch)));

  add(key("time.dem_step", K::Double, "s", d.time.dem_step, positive(),
          "DEM time step; at most a tenth of the shortest contact time.",
          RB_FIELD(double, c.time.dem_step)));
  add(key("time.gas_step", K::Double, "s", d.time.gas_step, positive(),
          "Gas time step; a whole multiple of time.dem_step.", RB_FIELD(double, c.time.gas_step)));
  add(key("time.end", K::Double, "s", d.time.end, positive(), "Simulated time at which a run ends.",
          RB_FIELD(double, c.time.end)));
  add(key("time.average_start", K::Double, "s", d.time.average_start, non_negative(),
          "Start of the measuring window (means and fluctuations); before it the bed settles.",
          RB_FIELD(double, c.time.average_start)));

  add(key("packing.insert_solids_fraction", K::Double, "-", d.packing.insert_solids_fraction,
          closed(0.01, 0.3), "Solids fraction of the region the rods are inserted into.",
          RB_FIELD(double, c.packing.insert_solids_fraction)));
  add(key("packing.insert_velocity", K::Double, "m/s", d.packing.insert_velocity, closed(0, 10),
          "Downward speed of inserted rods.", RB_FIELD(double, c.packing.insert_velocity)));
  add(key("packing.kinetic_energy_threshold", K::Double, "J", d.packing.kinetic_energy_threshold,
          positive(), "Pouring stops when the kinetic energy per rod falls below this.",
          RB_FIELD(double, c.packing.kinetic_energy_threshold)));
  add(key("packing.max_time", K::Double, "s", d.packing.max_time, positive(),
          "Longest simulated pouring time before packing fails.",
          RB_FIELD(double, c.packing.max_time)));
  add(key("packing.dem_step", K::Double, "s", d.packing.dem_step, positive(),
          "DEM step while pouring; at most a tenth of the shortest contact time.",
          RB_FIELD(double, c.packing.dem_step)));

  add(key("packing.reference_height", K::Double, "m", d.packing.reference_height, non_negative(),
          "Measured packed bed height (the paper's value); sets the voidage of the Ergun estimate "
          "in rodbed info and is compared with the poured bed. 0 = unknown (voidage 0.45 used).",
          RB_FIELD(double, c.packing.reference_height)));

  add(key("packing.friction_particle", K::Double, "-", d.packing.friction_particle, closed(-1, 10),
          "Rod-rod friction while the rods fall; the contact value is restored for the final "
          "settling. Negative: contact.friction_particle throughout.",
          RB_FIELD(double, c.packing.friction_particle)));
  add(key("packing.friction_wall", K::Double, "-", d.packing.friction_wall, closed(-1, 10),
          "Rod-wall friction while the rods fall, as packing.friction_particle. Negative: "
          "contact.friction_wall throughout.",
          RB_FIELD(double, c.packing.friction_wall)));

  add(key("output.snapshot_interval", K::Double, "s", d.output.snapshot_interval, positive(),
          "Simulated time between ParaView snapshots.",
          RB_FIELD(double, c.output.snapshot_interval)));
  add(key("output.checkpoint_interval", K::Double, "s", d.output.checkpoint_interval, positive(),
          "Simulated time between restart checkpoints (one is also written at the end).",
          RB_FIELD(double, c.output.checkpoint_interval)));
  add(key("output.timeseries_interval", K::Double, "s", d.output.timeseries_interval, positive(),
          "Simulated time between rows of timeseries.csv.",
          RB_FIELD(double, c.output.timeseries_interval)));
  add(key("output.snapshots", K::Bool, "-", d.output.snapshots, any(), "Write snapshots.",
          RB_FIELD(bool, c.output.snapshots)));
  add(key("output.profile_bin", K::Double, "m", d.output.profile_bin, positive(),
          "Bin height of the solids-fraction profile used for the bed height.",
          RB_FIELD(double, c.output.profile_bin)));

  add(key("guards.max_overlap", K::Double, "-", d.guards.max_overlap, open_closed(0, 1),
          "Largest overlap allowed, as a fraction of the smaller diameter; above it a run stops.",
          RB_FIELD(double, c.guards.max_overlap)));
  add(key("guards.check_interval", K::Int, "-", static_cast<long long>(d.guards.check_interval),
          closed(1, 1e6), "DEM steps between the NaN / lost-rod / overlap checks.",
          RB_FIELD(long long, c.guards.check_interval)));
  return s;
}

#undef RB_FIELD

}  // namespace

const std::vector<KeyDef>& case_schema() {
  static const std::vector<KeyDef> schema = build_schema();
  return schema;
}

const std::vector<ListDef>& case_lists() {
  static const std::vector<ListDef> lists = {
      {"particles", "Rod species (a list; mixtures of sizes and aspect ratios are allowed).",
       [](const Case& c) { return c.particles.size(); },
       [](Case& c, std::size_t n) { c.particles.resize(n); }},
      {"walls.planes", "Extra planar particle walls (a list), e.g. the sides of a hopper.",
       [](const Case& c) { return c.walls.planes.size(); },
       [](Case& c, std::size_t n) { c.walls.planes.resize(n); }},
  };
  return lists;
}

std::string case_schema_markdown() {
  std::ostringstream out;
  out << "# Case-file reference\n\n"
      << "A case is a YAML file. Every key is optional and takes the default below, except that\n"
      << "`particles` must list at least one species for a run. Unknown keys are errors (with the\n"
      << "nearest valid key suggested); values outside the range are errors naming the file and\n"
      << "the key. Any key can be overridden on the command line with `--set key.path=value`;\n"
      << "list entries are addressed as `particles.0.count`. `rodbed` writes the resolved case\n"
      << "(defaults and overrides applied) to `OUT/case.yaml`.\n\n"
      << "This page is generated by `rodbed info --schema` from the schema in\n"
      << "`src/rodbed/case/schema.cpp`; a test keeps the two equal.\n\n"
      << "Further checks that involve several keys: `time.dem_step` and `packing.dem_step` at "
         "most\n"
      << "a tenth of the shortest binary contact time; `time.gas_step` a whole multiple of\n"
      << "`time.dem_step`; `gas.cell_size` (when set) tiles `domain.size`; every rod shorter than\n"
      << "each side of the box; the rods' volume below 60 % of the box; `length >= diameter`.\n\n"
      << "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
  auto kind_name = [](const KeyDef& k) -> std::string {
    switch (k.kind) {
      case KeyKind::Bool:
        return "bool";
      case KeyKind::Int:
        return "integer";
      case KeyKind::Double:
        return "number";
      case KeyKind::String:
        return "string";
      case KeyKind::Choice:
        return "choice";
      case KeyKind::Vector3:
        return "3 numbers";
      case KeyKind::Integer3:
        return "3 integers";
    }
    return "";
  };
  for (const auto& k : case_schema()) {
    std::string allowed;
    if (k.kind == KeyKind::Choice) {
      for (const auto& c : k.choices) allowed += (allowed.empty() ? "" : ", ") + ("`" + c + "`");
    } else if (k.kind == KeyKind::Bool || k.kind == KeyKind::String) {
      allowed = "-";
    } else {
      allowed = k.range.describe();
    }
    std::string def = format_value(k.default_value);
    if (k.list == "particles" && k.path == "count") def = "(required)";
    out << "| `" << k.full_path() << "` | " << kind_name(k) << " | " << k.unit << " | `" << def
        << "` | " << allowed << " | " << k.doc << " |\n";
  }
  out << "\nLists:\n\n";
  for (const auto& l : case_lists()) out << "- `" << l.path << "`: " << l.doc << "\n";
  return out.str();
}

}  // namespace rodbed
