#include "rodbed/analysis/solids_profile.hpp"

#include <algorithm>
#include <cmath>

#include "rodbed/core/constants.hpp"
#include "rodbed/core/error.hpp"

#include <fmt/format.h>

namespace rodbed::analysis {

namespace {

// Antiderivative of the semicircle law's CDF F(u) = 1/2 + (u sqrt(1 - u^2) + asin u) / pi, the
// share of a uniform disk (radius 1) below u when projected on a line in its plane:
// Phi(u) = 0 for u <= -1, u for u >= 1.
double integrated_disk_cdf(double u) {
  if (u <= -1.0) return 0.0;
  if (u >= 1.0) return u;
  const double w = std::sqrt(1.0 - u * u);
  return 0.5 * u + (u * std::asin(u) + w - w * w * w / 3.0) / kPi;
}

double disk_cdf(double u) {
  u = std::clamp(u, -1.0, 1.0);
  return 0.5 + (u * std::sqrt(1.0 - u * u) + std::asin(u)) / kPi;
}

// Share below height x of a slice centred at z whose axis extent is a uniform box of half-height
// b and whose disk spreads over half-height h: the box convolved with the semicircle law.
double slice_cdf(double x, double z, double b, double h, double bin) {
  const double tiny = 1e-9 * bin;
  if (h < tiny && b < tiny) return x >= z ? 1.0 : 0.0;
  if (h < tiny) return std::clamp((x - z + b) / (2.0 * b), 0.0, 1.0);
  if (b < tiny) return disk_cdf((x - z) / h);
  return h / (2.0 * b) *
         (integrated_disk_cdf((x - z + b) / h) - integrated_disk_cdf((x - z - b) / h));
}

// Calls visit(s, ds, r, volume) for each slice of the rod: position s along the axis from the
// centre, thickness ds, disk radius r. The shaft is cut exactly into cylinder disks; each cap by
// the midpoint rule, rescaled to the exact hemisphere volume.
template <class Visit>
void for_each_slice(double radius, double shaft, double pz, double bin, Visit&& visit) {
  const int n_shaft =
      shaft > 0 ? std::clamp(static_cast<int>(std::ceil(2.0 * shaft * pz / bin)), 1, 256) : 0;
  for (int k = 0; k < n_shaft; ++k) {
    const double ds = shaft / n_shaft;
    visit(-0.5 * shaft + (k + 0.5) * ds, ds, radius, kPi * radius * radius * ds);
  }
  const int n = std::clamp(static_cast<int>(std::ceil(4.0 * radius * pz / bin)), 4, 64);
  const double ds = radius / n;
  // Midpoint sum pi ds sum_k (R^2 - ((k + 1/2) ds)^2), with sum_k (k + 1/2)^2 = n (4 n^2 - 1) / 12.
  const double midpoint_volume =
      kPi * ds * (n * radius * radius - ds * ds * n * (4.0 * n * n - 1.0) / 12.0);
  const double scale = (2.0 / 3.0) * kPi * radius * radius * radius / midpoint_volume;
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) * ds;  // distance from the cap's centre
    const double r2 = radius * radius - t * t;
    const double volume = scale * kPi * r2 * ds;
    visit(0.5 * shaft + t, ds, std::sqrt(r2), volume);
    visit(-0.5 * shaft - t, ds, std::sqrt(r2), volume);
  }
}

// Not the coupling's 16 satellites (docs/model.md section 6): the paper's bed-height rule
// differentiates phi_s(z) on bins much finer than the gas cells, where 4 satellite planes per rod
// would make an upright rod four spikes; each rod is sliced exactly (total V_p) instead.
void deposit_rod(const Vec3& centre, const Vec3& axis_in, double diameter, double total_length,
                 double bin, std::vector<double>& volume_per_bin) {
  const int n_bins = static_cast<int>(volume_per_bin.size());
  const Vec3 p = axis_in.normalized();
  const double pz = std::abs(p.z());
  const double spread = std::sqrt(std::max(0.0, 1.0 - pz * pz));  // disk's vertical half-width / r
  for_each_slice(0.5 * diameter, total_length - diameter, pz, bin,
                 [&](double s, double ds, double radius, double volume) {
                   const double z = centre.z() + s * p.z();
                   const double b = 0.5 * ds * pz;
                   const double h = radius * spread;
                   const int first = static_cast<int>(std::floor((z - b - h) / bin));
                   const int last = static_cast<int>(std::floor((z + b + h) / bin));
                   double below = 0;  // share below the lower edge of bin k (0 at `first`)
                   for (int k = first; k <= last; ++k) {
                     const double upto = k == last ? 1.0 : slice_cdf((k + 1) * bin, z, b, h, bin);
                     // Volume outside the box (an overlap with floor or lid) stays in the end bins.
                     volume_per_bin[static_cast<std::size_t>(std::clamp(k, 0, n_bins - 1))] +=
                         volume * (upto - below);
                     below = upto;
                   }
                 });
}

// Height below which half the solids lie (a uniform bed of height H gives H / 2).
double median_volume_height(const BedProfile& profile) {
  double total = 0;
  for (const double phi : profile.solids_fraction) total += phi;
  double below = 0;
  for (std::size_t k = 0; k < profile.solids_fraction.size(); ++k) {
    const double phi = profile.solids_fraction[k];
    if (below + phi >= 0.5 * total && phi > 0) {
      return profile.bin * (static_cast<double>(k) + (0.5 * total - below) / phi);
    }
    below += phi;
  }
  return 0;
}

double lowest_height(const BedProfile& profile, const BedHeightOptions& options) {
  if (options.min_height >= 0) return options.min_height;
  return std::min(2.0 * profile.longest_rod, median_volume_height(profile));
}

}  // namespace

BedProfile solids_fraction_profile(const RodView& rods, const Vec3& domain, double bin) {
  if (!(bin > 0) || !(domain.z() > 0)) {
    throw InputError("solids-fraction profile: bin and domain height must be positive");
  }
  const int n = std::max(1, static_cast<int>(std::lround(domain.z() / bin)));
  BedProfile profile;
  profile.bin = domain.z() / n;
  std::vector<double> volume(static_cast<std::size_t>(n), 0.0);
  for (std::size_t i = 0; i < rods.size(); ++i) {
    const double length = rods.total_length(i);
    profile.longest_rod = std::max(profile.longest_rod, length);
    deposit_rod(rods.position[i], rods.axis[i], rods.diameter(i), length, profile.bin, volume);
  }
  const double slab = domain.x() * domain.y() * profile.bin;
  profile.solids_fraction.resize(volume.size());
  std::transform(volume.begin(), volume.end(), profile.solids_fraction.begin(),
                 [slab](double v) { return v / slab; });
  return profile;
}

std::vector<double> smooth_121(std::vector<double> values, int passes) {
  const std::size_t n = values.size();
  if (n < 2) return values;
  std::vector<double> next(n);
  for (int p = 0; p < passes; ++p) {
    for (std::size_t k = 0; k < n; ++k) {
      const double left = values[k == 0 ? 1 : k - 1];
      const double right = values[k + 1 == n ? n - 2 : k + 1];
      next[k] = 0.25 * left + 0.5 * values[k] + 0.25 * right;
    }
    values.swap(next);
  }
  return values;
}

double bed_height(const BedProfile& profile, const BedHeightOptions& options) {
  const std::size_t n = profile.solids_fraction.size();
  if (n < 2) return 0;
  const std::vector<double> phi = smooth_121(profile.solids_fraction, options.smoothing_passes);
  const double z_min = lowest_height(profile, options);
  // fall[k] = -d phi/dz * bin at the boundary z = (k+1) bin between bins k and k+1.
  std::vector<double> fall(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) fall[k] = phi[k] - phi[k + 1];
  std::size_t best = n;  // none yet
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double z = static_cast<double>(k + 1) * profile.bin;
    if (z < z_min) continue;
    if (best == n || fall[k] > fall[best]) best = k;
  }
  if (best == n || !(fall[best] > 0)) return 0;
  double z = static_cast<double>(best + 1) * profile.bin;
  if (best > 0 && best + 2 < n) {
    const double gl = fall[best - 1], g0 = fall[best], gr = fall[best + 1];
    const double curvature = gl - 2.0 * g0 + gr;
    if (curvature < 0) {
      z += profile.bin * std::clamp(0.5 * (gl - gr) / curvature, -0.5, 0.5);
    }
  }
  return z;
}

double solids_height(const BedProfile& profile, double fraction) {
  if (!(fraction > 0 && fraction <= 1))
    throw InputError(fmt::format("solids_height: fraction {} is outside (0, 1]", fraction));
  double total = 0;
  for (double phi : profile.solids_fraction) total += phi;
  if (!(total > 0)) return 0;
  const double target = fraction * total;
  double below = 0;
  for (std::size_t k = 0; k < profile.solids_fraction.size(); ++k) {
    const double phi = profile.solids_fraction[k];
    if (phi > 0 && below + phi >= target)
      return (static_cast<double>(k) + (target - below) / phi) * profile.bin;
    below += phi;
  }
  return static_cast<double>(profile.solids_fraction.size()) * profile.bin;
}

double mean_solids_fraction_below(const BedProfile& profile, double height) {
  if (!(height > 0)) return 0;
  double integral = 0;
  for (std::size_t k = 0; k < profile.solids_fraction.size(); ++k) {
    const double lo = static_cast<double>(k) * profile.bin;
    const double overlap = std::min(lo + profile.bin, height) - lo;
    if (overlap > 0) integral += profile.solids_fraction[k] * overlap;
  }
  return integral / height;
}

}  // namespace rodbed::analysis
