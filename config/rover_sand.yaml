# The four-wheel rover (urdf/rover_4w.urdf) from hard ground into a patch of sand: the strip (x -1.0 ..
# 0.3 m, 1.2 m wide) levelled with a bin 1.0 m long, 0.8 m wide and 0.08 m deep, wide enough for the
# rover's 0.5 m track with its 0.1 m wheels 0.15 m from either wall. The sand is the small bin's
# (config/sand_bin_small.yaml, spheres of 5-7 mm), about 30,000 spheres. Make its bed once with
#   rosrun fedem_terramechanics make_bed --config config/rover_sand.yaml
rover:
  wheel_links: [wheel_fl, wheel_fr, wheel_rl, wheel_rr]
  initial_x_m: 0.0          # the front wheels 5 cm before the sand, the rear ones 0.55 m
  exchange_period_s: 1.6e-4   # 10 terrain steps
terrain:
  model: dem
  rigid: {x_start_m: -1.0, length_m: 1.3, width_m: 1.2, cells_x: 26, cells_y: 12}
  dem:
    bed_file: beds/rover_sand.fedembed
    bin_lo_m: [0.3, -0.4, -0.08]
    bin_hi_m: [1.3, 0.4, 0.0]
    sand:
      material: {youngs_modulus_pa: 1.0e8, poisson_ratio: 0.3, density_kg_m3: 2400.0}
      contact: {friction: 0.8, rolling_friction: 0.8, rolling_model: elastic_plastic, rolling_damping_ratio: 0.3,
                damping_model: restitution, restitution: 0.3}
    time_step_s: 1.6e-5
    impact_speed_m_s: 0.5
    domain_lo_m: [-1.2, -0.7, -0.2]
    domain_hi_m: [1.6, 0.7, 0.6]
    generation_method: hierarchical
    generation: {seed: 1, radius_min_m: 0.005, radius_max_m: 0.007}
    consolidation: {max_time_s: 1.0}
    guards: {max_overlap_fraction: 0.35, max_surface_overlap_fraction: 0.95, remove_escaped: true}
    active_region: {enabled: true, behind_m: 0.3, ahead_m: 0.5}
    skin_m: 0.002
    sleep: {enabled: true, speed_m_s: 0.002, wake_speed_m_s: 0.02, rest_steps: 2000, wake_distance_m: 0.05}
integrator:
  time_step_s: 1.6e-5
# The single-wheel rig in the same bed, for the rover's wheels to be set against (docs/rover.md, "On
# sand"): the rover's front-left wheel, carrying a quarter of the rover with a 120 kg payload, in its
# lane (0.25 m left of the middle, 0.15 m from the wall), from the strip into the sand. sim_node reads
# these two sections, the rover the rover section.
#   scripts/sand_sweep.py --config config/rover_sand.yaml --urdf urdf/rover_4w.urdf --slips 0,0.03,0.1
#     --angular-velocity 2.4 --end-x 1.15
rig:
  vertical_load_n: 392.4
  initial_x_m: 0.0
  lane_y_m: 0.25
node:
  wheel_link: wheel_fl
  wheel_joint: wheel_fl_joint
