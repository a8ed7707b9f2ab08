# The four-wheel rover (urdf/rover_4w.urdf) on hard ground: the strip of seed Tables 1-2, made wide
# enough for its 0.5 m track (its wheels 0.1 m wide). The rover's own settings (its wheel links, start,
# coupling period) are in its `rover` section (include/fedem_terramechanics/vehicle/rover_config.h).
terrain:
  model: rigid
  rigid: {x_start_m: -1.0, length_m: 6.0, width_m: 1.2, cells_x: 120, cells_y: 12}
integrator:
  time_step_s: 1.0e-4
rover:
  wheel_links: [wheel_fl, wheel_fr, wheel_rl, wheel_rr]
  initial_x_m: 0.0
  exchange_period_s: 1.0e-3   # 10 terrain steps; the stable estimate is 2.04 ms, the measured limit 4-5 ms
