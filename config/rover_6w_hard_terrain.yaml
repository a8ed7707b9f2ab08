# The six-wheel rocker-bogie rover (urdf/rover_6w_rocker_bogie.urdf) on hard ground: the strip of seed
# Tables 1-2, made wide enough for its 0.6 m track (its wheels 0.08 m wide). The rover's own settings
# are in its `rover` section (include/fedem_terramechanics/vehicle/rover_config.h).
terrain:
  model: rigid
  rigid: {x_start_m: -1.0, length_m: 6.0, width_m: 1.2, cells_x: 120, cells_y: 12}
integrator:
  time_step_s: 1.0e-4
rover:
  wheel_links: [wheel_fl, wheel_ml, wheel_rl, wheel_fr, wheel_mr, wheel_rr]
  initial_x_m: 0.0
  initial_clearance_m: 0.0005   # set down gently: a drop locks the linkage's loads in by the wheels' friction
  exchange_period_s: 1.0e-3   # 10 terrain steps
