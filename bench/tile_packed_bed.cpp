// Makes a wide packed bed for the scaling benchmarks (BENCHMARKS.md) from a packed one: the
// rods of PACKED.h5 side by side NX times along x and NY times along y (IDs offset per tile,
// the pair springs carried over, wall springs dropped), settled for STEPS DEM steps of the case
// (its walls, dt and gravity; the seams relax), and saved as a packed state. CASE's domain is
// NX x NY times the packed bed's. Pouring a 250k-rod bed takes hours on two cores; this takes
// minutes and gives the same local packing.
//
//   tile_packed_bed CASE.yaml PACKED.h5 NX NY STEPS OUT.h5 [THREADS]
#include <iostream>
#include <string>

#include <fmt/format.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/sim/state_io.hpp"

int main(int argc, char** argv) {
  using namespace rodbed;
  if (argc < 7) {
    std::cerr << "usage: tile_packed_bed CASE.yaml PACKED.h5 NX NY STEPS OUT.h5 [THREADS]\n";
    return 2;
  }
  try {
    Case c = load_case(argv[1], {});
    const int nx = std::stoi(argv[3]), ny = std::stoi(argv[4]);
    const long long steps = std::stoll(argv[5]);
    if (argc > 7) c.threads = std::stoi(argv[7]);
    if (nx < 1 || ny < 1 || steps < 0) throw InputError("(command line)", "NX NY STEPS", ">= 1");
    const Checkpoint cp = read_checkpoint(argv[2]);
    const ParticleStore& tile = cp.particles;
    const auto n = static_cast<std::int64_t>(tile.n_owned);
    std::int64_t id_span = 0;
    for (std::size_t i = 0; i < tile.n_owned; ++i) id_span = std::max(id_span, tile.id[i] + 1);
    const double w = c.domain[0] / nx, d = c.domain[1] / ny;

    DemSystem dem(c);
    ParticleStore& ps = dem.particles();
    ps.reserve(static_cast<std::size_t>(n * nx * ny));
    std::vector<ContactRecord> records;
    for (int ty = 0; ty < ny; ++ty)
      for (int tx = 0; tx < nx; ++tx) {
        const std::int64_t offset = id_span * (ty * nx + tx);
        const Vec3 shift(tx * w, ty * d, 0.0);
        for (std::size_t i = 0; i < tile.n_owned; ++i) {
          const std::size_t k = ps.add(tile.id[i] + offset, tile.shape[i], tile.position[i] + shift,
                                       tile.orientation[i], tile.velocity[i], tile.omega[i]);
          ps.orientation[k] = tile.orientation[i];  // bit for bit, not renormalised
          ps.axis[k] = tile.axis[i];
        }
        for (ContactRecord r : cp.contacts) {
          if (r.id_j < 0) continue;  // a wall of the tile may be a seam here
          r.id_i += offset;
          r.id_j += offset;
          records.push_back(r);
        }
      }
    dem.import_contacts(records);
    for (long long s = 0; s < steps; ++s) dem.step(c.time.dem_step);
    const DemStats st = dem.stats();
    const double rods = static_cast<double>(ps.n_owned);
    std::cout << fmt::format(
        "{} rods ({} x {} tiles of {}), {} steps: {:.3f} rod and {:.3f} wall contacts per rod, "
        "kinetic energy {:.3g} J per rod, max overlap {:.3f} % of d\n",
        ps.n_owned, nx, ny, n, steps, static_cast<double>(st.contacts_particle) / rods,
        static_cast<double>(st.contacts_wall) / rods,
        (st.kinetic_translational + st.kinetic_rotational) / rods, 100.0 * st.max_overlap_fraction);
    dem.set_time(0.0);
    dem.set_step_count(0);
    save_state(argv[6], kStatePacked, c, dem, nullptr, 0);
    std::cout << "saved " << argv[6] << "\n";
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
