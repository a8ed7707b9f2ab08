# Default scene: the single-wheel rig on the hard-terrain strip (seed Tables 1-2 materials).
# Every key equals its default (the node's in include/fedem_terramechanics/ros/node_config.h, the rest
# in include/fedem_terramechanics/core/rig/scene_config.h; tests check both).
# Units are in the key names; see docs/node.md for the conventions (frames, slip, sinkage datum).
node:
  wheel_link: wheel
  wheel_joint: wheel_joint
  world_frame: world
  frame_prefix: ""               # before the rig's frames: "a/" for a second simulator
  hub_frame: wheel_hub           # wheel centre, world axes (x along travel, z up)
  wrench_frame: hub              # wheel_wrench in: hub | wheel (the spinning link)
  publish_rate_hz: 100.0
  cloud_rate_hz: 5.0
  cloud_stride: 1
  cloud_behind_m: 0.0            # the cloud only this far behind / ahead of the wheel (0: no limit)
  cloud_ahead_m: 0.0
  diagnostics_rate_hz: 1.0
  real_time_factor_cap: 0.0      # 0: as fast as possible
  lock_step: false               # true: one control period per received WheelCommand
  control_period_s: 0.01
  end_time_s: 0.0                # 0: run until shut down
  state_file: fedem_state.bin    # relative: under $ROS_HOME/fedem_terramechanics
  exit_on_divergence: true
rig:
  mode: slip                     # slip | free
  vertical_load_n: 1295.0        # seed: wheel weight + external load
  vertical_mass_kg: 0.0          # 0: load / g
  carriage_mass_kg: 0.0          # 0: the vertical mass
  towing_load_n: 0.0
  initial_x_m: 0.0
  initial_clearance_m: 0.005
  approach_speed_m_s: 0.05
  load_ramp_time_s: 0.2
  settle_time_s: 0.3
  settle_damping_rate_per_s: 30.0
  max_angular_velocity_rad_s: 50.0   # commands beyond are refused
  max_linear_velocity_m_s: 5.0
terrain:
  model: rigid
  rigid:
    x_start_m: -0.5
    length_m: 6.0
    width_m: 0.48
    surface_z_m: 0.0
    cells_x: 120
    cells_y: 4
    material: {youngs_modulus_pa: 7.5e10, poisson_ratio: 0.3, density_kg_m3: 2400.0}
wheel:
  material: {youngs_modulus_pa: 2.0e6, poisson_ratio: 0.49, density_kg_m3: 1800.0}
  contact_slices: 5
  mesh_probe_radius_m: 0.02
  terrain_contact:               # seed Table 2, wheel-hard terrain
    friction: 0.3
    rolling_friction: 0.0
    damping_model: rate          # rate: gamma = c m* | restitution: from e
    restitution: 0.5
    normal_damping_rate_per_s: 50.0
    tangential_damping_rate_per_s: 45.0
integrator:
  time_step_s: 2.0e-4
  max_step_fraction: 1.0
  allow_unstable_time_step: false
guards:
  max_speed_m_s: 20.0
  max_overlap_fraction: 0.25
