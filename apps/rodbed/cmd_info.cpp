#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/case/derived.hpp"
#include "rodbed/case/schema.hpp"
#include "rodbed/core/error.hpp"
#include "run_setup.hpp"

namespace rodbed::app {

int cmd_info(const CommonOptions& common, const InfoOptions& opts) {
  if (opts.schema) {
    std::cout << case_schema_markdown();
    return kExitOk;
  }
  if (common.case_file.empty()) throw InputError("(command line)", "case", "a case file is needed");
  const Case c = load_case(common.case_file, common.overrides);
  require_rods(c);
  print_case_warnings(c);
  const CaseInfo info = compute_case_info(c);
  if (opts.json) {
    nlohmann::json j;
    for (const auto& s : info.species) {
      j["species"].push_back({{"name", s.name},
                              {"count", s.count},
                              {"volume_m3", s.volume},
                              {"mass_kg", s.mass},
                              {"surface_area_m2", s.surface_area},
                              {"equivalent_diameter_m", s.equivalent_diameter},
                              {"sphericity", s.sphericity},
                              {"axial_inertia_kg_m2", s.axial_inertia},
                              {"transverse_inertia_kg_m2", s.transverse_inertia},
                              {"contact_time_pair_s", s.contact_time_pair},
                              {"contact_time_wall_s", s.contact_time_wall},
                              {"damping_pair_ns_per_m", s.damping_pair},
                              {"damping_wall_ns_per_m", s.damping_wall}});
    }
    j["bed_mass_kg"] = info.bed_mass;
    j["solids_volume_m3"] = info.solids_volume;
    j["pressure_drop_weight_pa"] = info.pressure_drop_weight;
    j["pressure_drop_buoyant_pa"] = info.pressure_drop_buoyant;
    j["shortest_contact_time_s"] = info.shortest_contact_time;
    j["recommended_dem_step_s"] = info.recommended_dem_step;
    j["dem_step_s"] = c.time.dem_step;
    j["ergun_voidage"] = info.ergun_voidage;
    j["ergun_umf_m_per_s"] = info.ergun_umf;
    j["gas_hydrostatic_head_pa"] = info.gas_hydrostatic_head;
    j["warnings"] = c.warnings;
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << fmt::format("case {} ({})\n", c.name, common.case_file);
  for (const auto& s : info.species) {
    std::cout << fmt::format(
        "species {} x {}\n"
        "  rod volume                 {:.6e} m^3\n"
        "  rod mass                   {:.6e} kg\n"
        "  volume-equivalent diameter {:.6e} m\n"
        "  sphericity                 {:.6f}\n"
        "  moments of inertia         axial {:.6e}, transverse {:.6e} kg m^2\n"
        "  binary contact time        {:.5e} s (pair), {:.5e} s (wall)\n"
        "  normal damping             {:.5e} N s/m (pair), {:.5e} N s/m (wall)\n",
        s.name, s.count, s.volume, s.mass, s.equivalent_diameter, s.sphericity, s.axial_inertia,
        s.transverse_inertia, s.contact_time_pair, s.contact_time_wall, s.damping_pair,
        s.damping_wall);
  }
  std::cout << fmt::format(
      "DEM step                     {:.3e} s (case); t_c/20 = {:.3e} s\n"
      "bed mass                     {:.5f} kg\n"
      "fluidised-bed pressure drop  {:.2f} Pa (weight / area), {:.2f} Pa with buoyancy\n"
      "Ergun minimum fluidisation   {:.3f} m/s (voidage {:.4f})\n"
      "gas hydrostatic head         {:.2f} Pa\n",
      c.time.dem_step, info.recommended_dem_step, info.bed_mass, info.pressure_drop_weight,
      info.pressure_drop_buoyant, info.ergun_umf, info.ergun_voidage, info.gas_hydrostatic_head);
  return kExitOk;
}

}  // namespace rodbed::app
