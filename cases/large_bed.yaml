# The large pseudo-2D bed of Mahajan et al. (2018), Table 6: 32448 rods of aspect ratio 4
# (d_p = 3 mm, L_p = 12 mm) in a 0.3 m wide, 0.05 m deep, 2 m tall box.
# Units are SI. Every key is documented in docs/case-file.md.
name: large_bed
seed: 1
domain:
  size: [0.3, 0.05, 2.0]         # width x, depth y, height z (m)
gravity: [0.0, 0.0, -9.81]

particles:
  - name: rod
    count: 32448
    diameter: 3.0e-3
    length: 12.0e-3
    density: 1395.0

contact:
  model: linear_spring_dashpot
  stiffness_normal: 6000.0
  restitution_normal: 0.43
  restitution_tangential: 0.76
  friction_particle: 0.46
  friction_wall: 0.33
  rolling_friction_particle: 0.025
  rolling_friction_wall: 0.025
  tangential_lever: radius
  flat_wall_damping: split

neighbour:
  skin: 1.0e-3

gas:
  density: 1.2
  viscosity: 1.568e-5
  inlet_velocity: 2.4            # the paper sweeps 0.2 to 3.2
  cells: [12, 3, 120]
  wall_condition: no_slip
  outlet_pressure: 0.0
  pressure_corrections: 2
  gravity: true

coupling:
  preset: HDF
  di_felice_log: log10
  voidage_scaling: consistent
  lift: "off"
  torque: "off"
  pressure_gradient_force: true

time:
  dem_step: 1.5e-5               # t_c / 20
  gas_step: 1.5e-4
  end: 20.0
  average_start: 5.0

packing:
  insert_solids_fraction: 0.12
  kinetic_energy_threshold: 1.0e-9
  max_time: 5.0
  dem_step: 2.0e-5
  reference_height: 0.307
  # The rods fall with rod-rod friction 0.3, then settle with contact.friction_particle: with
  # the Table 6 value throughout the poured bed is 5-7 % taller than the measured height
  # (docs/validation.md, "Packing by pouring"). -1 pours with the contact value.
  friction_particle: 0.3

output:
  snapshot_interval: 0.05
  checkpoint_interval: 1.0
  timeseries_interval: 1.0e-3
  profile_bin: 3.0e-3

guards:
  max_overlap: 0.2
