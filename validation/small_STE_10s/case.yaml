# resolved case (defaults and overrides applied) written by rodbed
name: small_bed
seed: 1
threads: 1
domain:
  size: [0.1, 0.014, 1]
gravity: [0, 0, -9.81]
initial_state: cases/packed/small_bed_seed1.h5
contact:
  model: linear_spring_dashpot
  stiffness_normal: 6000
  restitution_normal: 0.43
  restitution_tangential: 0.76
  friction_particle: 0.58
  friction_wall: 0.33
  rolling_friction_particle: 0.025
  rolling_friction_wall: 0.025
  tangential_lever: radius
  clip_normal_force: false
  flat_wall_damping: split
walls:
  box: true
  planes:
    []
neighbour:
  skin: 0.0005
  rebalance_above: 1.1
gas:
  enabled: true
  density: 1.2
  viscosity: 1.568e-05
  inlet_velocity: 2
  cells: [12, 3, 120]
  cell_size: [0, 0, 0]
  wall_condition: no_slip
  outlet_pressure: 0
  pressure_corrections: 2
  gravity: true
  pressure_solver: auto
  over_processes: auto
  solver_tolerance: 1e-10
  solver_max_iterations: 500
  max_cfl: 0.5
coupling:
  enabled: true
  preset: STE
  drag: sanjeevi
  voidage: tenneti
  di_felice_log: log10
  hoelzer_log: ln
  voidage_scaling: consistent
  lift: off
  torque: off
  rotational_torque: off
  torque_factor: 1
  lift_torque_voidage: drag
  pressure_gradient_force: true
  max_exchange_coefficient: 1000000
  allow_shape_mismatch: false
time:
  dem_step: 5e-06
  gas_step: 0.0001
  end: 10
  average_start: 2
packing:
  insert_solids_fraction: 0.12
  insert_velocity: 0
  kinetic_energy_threshold: 1e-10
  max_time: 4
  dem_step: 1e-05
  reference_height: 0.106
  friction_particle: 0.3
  friction_wall: -1
output:
  snapshot_interval: 0.05
  checkpoint_interval: 0.25
  timeseries_interval: 0.001
  snapshots: true
  profile_bin: 0.0015
guards:
  max_overlap: 0.2
  check_interval: 100
particles:
  - name: rod
    count: 8070
    diameter: 0.0015
    length: 0.006
    density: 1395
