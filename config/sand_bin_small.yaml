# Small default sand bin: the hard strip (x -0.6 .. 0) leading into a bin of sand 0.8 m long, 0.3 m
# wide and 0.1 m deep (about 14,000 spheres of 5-7 mm). Make its bed once with
#   rosrun fedem_terramechanics make_bed --config config/sand_bin_small.yaml
# (minutes on 2 cores; reused afterwards). The sand is the package's stable default: E = 100 MPa
# instead of the seed's 75 GPa (docs/model.md, "Stability"). Sand-sand friction 0.8 and rolling
# friction 0.8 with the elastic-plastic rolling spring (angle of repose 31.6 deg, the mean of three
# angle_of_repose columns: 33.1, 29.4, 32.3), consolidated under gravity with its own friction as
# the seed does (as settled: packing fraction 0.55). The main job (scripts/run_demo.sh) runs its slip
# sweep.
rig:
  initial_x_m: -0.2
  load_ramp_time_s: 0.15
  settle_time_s: 0.15
terrain:
  model: dem
  rigid: {x_start_m: -0.6, length_m: 0.6, width_m: 0.3, cells_x: 12, cells_y: 2}
  dem:
    bed_file: beds/sand_bin_small.fedembed
    bin_lo_m: [0.0, -0.15, -0.1]
    bin_hi_m: [0.8, 0.15, 0.0]
    sand:
      material: {youngs_modulus_pa: 1.0e8, poisson_ratio: 0.3, density_kg_m3: 2400.0}
      contact: {friction: 0.8, rolling_friction: 0.8, rolling_model: elastic_plastic, rolling_damping_ratio: 0.3,
                damping_model: restitution, restitution: 0.3}
    # 12 % of the Rayleigh time of the smallest sphere. Not 2e-5 (15 %): the spin of a grain held by a
    # dozen neighbours at 10-40 % overlap (a force chain under the wheel) grows at 2e-5 with these
    # contacts and decays at 1.6e-5 (test_spin_mode measures both; core/contact/spin_mode.h predicts the limit).
    time_step_s: 1.6e-5
    # The Hertz-time limit is taken at the fastest speed in the scene, the wheel's rim speed r w = 0.8 m/s.
    impact_speed_m_s: 0.8
    domain_lo_m: [-0.8, -0.6, -0.2]
    domain_hi_m: [1.2, 0.6, 0.6]
    generation_method: hierarchical
    generation: {seed: 1, radius_min_m: 0.005, radius_max_m: 0.007}
    consolidation: {max_time_s: 1.0}
    # Under the wheel's 1295 N the 100 MPa spheres overlap up to about 10 % of a radius in steady travel
    # (Hertz: 13 N on a 6 mm sphere is 4 % on average) and up to 20-30 % in force chains when the wheel
    # runs onto the dense bed at 0.8 m/s; the guard is there to catch divergence, so it stops at 35 %.
    # A grain pinched at the wheel's edge (the seed's 2 MPa wheel takes grains a third of their radius
    # deep and gives the energy back when one slips out) can be thrown clear of the domain: it is
    # removed and counted (the pass log's "removed" count) instead of stopping the pass.
    # A grain the sand presses into the soft wheel past 95 % of its radius is about to go through its
    # skin (past 100 % the contact turns round and shoots it inside the closed wheel, where it stays):
    # it is removed and counted too. Not at the engine's default 0.5: under the 1295 N load hundreds of
    # grains pass 50 % in the 2 MPa wheel and come out again (removing them, measured on the seed bin,
    # took 695 grains from under the wheel and let it sink 38 mm).
    guards: {max_overlap_fraction: 0.35, max_surface_overlap_fraction: 0.95, remove_escaped: true}
    # Only the sand from 0.3 m behind to 0.5 m ahead of the wheel centre moves (docs/validation.md:
    # what the region costs against the whole bed moving).
    active_region: {enabled: true, behind_m: 0.3, ahead_m: 0.5}
    # Two more reductions (docs/benchmark.md, "Where a pass's time goes"; neither moves the slip
    # sweep's answers beyond the scatter of passes that differ by rounding alone): the neighbour list's
    # skin is 2 mm, not the engine's 1 mm (under the wheel grains move at up to its rim speed and the
    # list is rebuilt whenever one has moved half the skin: half as many rebuilds), and the sand at
    # rest sleeps - held still, costing only its flags - until the
    # wheel comes within 5 cm of it or a grain faster than 2 cm/s touches it. The bed is made without
    # either (make_bed consolidates every sphere with the engine's skin).
    skin_m: 0.002
    sleep: {enabled: true, speed_m_s: 0.002, wake_speed_m_s: 0.02, rest_steps: 2000, wake_distance_m: 0.05}
integrator:
  time_step_s: 1.6e-5
