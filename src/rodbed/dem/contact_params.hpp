// Constant contact parameters per pair type (shape i, shape j) and per shape against a wall
// (docs/model.md section 3.3, the corrected Table 3 of Mahajan et al. 2018). Built once from
// the case so the contact loop only indexes a table.
#pragma once

#include <vector>

#include "rodbed/case/case.hpp"
#include "rodbed/case/contact_models.hpp"
#include "rodbed/dem/particles.hpp"

namespace rodbed {

struct PairParams {
  double k_n = 0;           // normal spring (N/m)
  double zeta_n = 0;        // normal dashpot (N s/m)
  double k_t = 0;           // tangential spring (N/m)
  double zeta_t = 0;        // tangential dashpot (N s/m)
  double mu = 0;            // Coulomb friction
  double mu_roll = 0;       // rolling friction coefficient
  double contact_time = 0;  // t_c of the normal oscillator (s)
  // Squared natural frequencies k/M of the two oscillators (1/s^2); they correct the predicted
  // velocity the dashpots see for the spring's change over the step (contact_law.hpp).
  double omega2_n = 0, omega2_t = 0;
};

struct ContactParams {
  std::size_t n_shapes = 0;
  std::vector<PairParams> pair;       // [si * n_shapes + sj], symmetric
  std::vector<PairParams> wall;       // [si]: one cap against a wall, M_eff = m
  std::vector<PairParams> wall_flat;  // [si]: each cap when both caps touch one wall
  bool clip_normal_force = false;

  [[nodiscard]] const PairParams& between(std::size_t si, std::size_t sj) const {
    return pair[si * n_shapes + sj];
  }
};

// Lever arm l of the Pournin tangential effective mass for one rod.
double tangential_lever(const RodShape& s, TangentialLever lever);

// Tangential effective mass for a tangential impulse at the contact point (Pournin et al. 2005,
// docs/model.md section 3.3): 1/m_t = 1/m_i + 1/m_j + l_i^2/<I_i> + l_j^2/<I_j>. Pass
// nullptr for j against a wall.
double tangential_effective_mass(const RodShape& i, const RodShape* j, TangentialLever lever);

ContactParams make_contact_params(const ContactSpec& spec, const std::vector<RodShape>& shapes);

}  // namespace rodbed
