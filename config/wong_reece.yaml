# The semi-empirical terrain: the hard strip (x -0.6 .. 0) leading into Wong-Reece soil from x = 0
# (LETE sand, after Wong, Theory of Ground Vehicles; dry sand does not carry the seed's 1295 N on this 0.32 x 0.15 m wheel
# within half its radius, and the run is refused at set-up saying so). Runs far faster than real time:
#   scripts/run_demo.sh config/wong_reece.yaml
rig:
  initial_x_m: 0.3
terrain:
  model: wong_reece
  rigid: {x_start_m: -0.6, length_m: 0.6, width_m: 0.48, cells_x: 12, cells_y: 4}
  wong_reece:
    soil: lete_sand
    x_start_m: 0.0
    length_m: 20.0
    width_m: 0.48
