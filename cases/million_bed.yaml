# A bed of a million rods for the decomposition statistics past this machine (BENCHMARKS.md,
# "Distributed DEM: decomposition and a model past this machine"): the small bed of Mahajan et
# al. (2018) 31 times side by side along x and 4 times along y, 1000680 rods of d_p = 1.5 mm,
# L_p = 6 mm in a 3.1 m wide, 0.056 m deep box, so that the packing and contacts per rod stay
# those of the small bed (the wall contacts per rod fall to a third: the seams have no walls).
# Made from the packed small bed, not poured, with 0 settling steps (the seams are not relaxed,
# which the decomposition statistics do not need):
#   build/release/bench/tile_packed_bed cases/million_bed.yaml cases/packed/small_bed_seed1.h5 \
#     31 4 0 runs/million_bed_packed.h5 1
# The gas grid keeps the small bed's cell size (8.3 x 4.7 x 8.3 mm). It is a case for
# `rodbed decompose` and `rodbed bench`: one core steps its DEM at about 2.6e6 rod-steps/s
# (0.38 s per DEM step, 21 hours per simulated second). Under mpirun its gas grid is cut along
# the blocks (gas.over_processes = auto: the direct solver does not take a grid this wide).
# For the coupled benchmark it was settled for 200 steps:
#   build/release/bench/tile_packed_bed cases/million_bed.yaml cases/packed/small_bed_seed1.h5 \
#     31 4 200 runs/million_bed_200.h5 1
# Units are SI. Every key is documented in docs/case-file.md.
name: million_bed
seed: 1
domain:
  size: [3.1, 0.056, 1.0]        # width x, depth y, height z (m)
gravity: [0.0, 0.0, -9.81]

particles:
  - name: rod
    count: 1000680               # 31 x 4 x the small bed
    diameter: 1.5e-3             # d_p (m)
    length: 6.0e-3               # total length L_p, tip to tip (m)
    density: 1395.0              # kg/m^3

contact:
  model: linear_spring_dashpot
  stiffness_normal: 6000.0       # k_n (N/m)
  restitution_normal: 0.43       # e_n
  restitution_tangential: 0.76   # e_t (measured, section 3.2)
  friction_particle: 0.58
  friction_wall: 0.33
  rolling_friction_particle: 0.025
  rolling_friction_wall: 0.025
  tangential_lever: radius
  flat_wall_damping: split

neighbour:
  skin: 0.5e-3                   # m

gas:
  density: 1.2                   # kg/m^3
  viscosity: 1.568e-5            # Pa s
  inlet_velocity: 2.0            # superficial U0 (m/s); the paper sweeps 0.2 to 2.6
  cells: [372, 12, 120]         # the small bed's cell size
  wall_condition: no_slip
  outlet_pressure: 0.0
  pressure_corrections: 2
  gravity: true

coupling:
  preset: HDF                    # HDF | STE | STA
  di_felice_log: log10
  voidage_scaling: consistent
  lift: "off"                    # the paper has no lift or torque
  torque: "off"
  pressure_gradient_force: true

time:
  dem_step: 5.0e-6               # t_c / 22
  gas_step: 1.0e-4
  end: 20.0                      # the paper: 5 s to settle, then measure
  average_start: 5.0

packing:
  insert_solids_fraction: 0.12
  kinetic_energy_threshold: 1.0e-10   # J per rod
  max_time: 4.0
  dem_step: 1.0e-5
  reference_height: 0.106        # measured initial bed height (m)
  # The rods fall with rod-rod friction 0.3, then settle with contact.friction_particle: with
  # the Table 6 value throughout the poured bed is 5-7 % taller than the measured height
  # (docs/validation.md, "Packing by pouring"). -1 pours with the contact value.
  friction_particle: 0.3

output:
  snapshot_interval: 0.05
  checkpoint_interval: 1.0
  timeseries_interval: 1.0e-3
  profile_bin: 1.5e-3

guards:
  max_overlap: 0.2
