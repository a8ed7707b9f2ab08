# The seed's soil bin (Fig. 10): 1500 x 480 x 280 mm of sand, about 93,000 spheres of 5-7 mm, after a
# hard-terrain strip, with the seed's Table 2 contacts (the defaults of terrain.dem). Make its bed once
# (93,024 spheres fill it 0.19 m deep, so the sand's top is about 85 mm below the bin's rim, and the
# strip is levelled with it; minutes on 2 cores, docs/validation.md):
#   rosrun fedem_terramechanics make_bed --config config/seed_sand_bin.yaml
# then scripts/run_demo.sh config/seed_sand_bin.yaml. The sand is the small bin's calibrated one
# (config/sand_bin_small.yaml: friction 0.8, elastic-plastic rolling friction 0.8, as settled) with
# the package's stable modulus (100 MPa). The seed's own pair, E = 75 GPa with dt = 1e-5 s, is twice the
# Rayleigh time: config/seed_parameters.yaml holds it, and the time-step check refuses it with both
# figures (allow_unstable_time_step: true runs it anyway).
rig:
  initial_x_m: -0.3
  load_ramp_time_s: 0.15
  settle_time_s: 0.15
terrain:
  model: dem
  rigid: {x_start_m: -0.8, length_m: 0.8, width_m: 0.48, cells_x: 16, cells_y: 4}
  dem:
    bed_file: beds/seed_sand_bin.fedembed
    bin_lo_m: [0.0, -0.24, -0.28]
    bin_hi_m: [1.5, 0.24, 0.0]
    sand:
      material: {youngs_modulus_pa: 1.0e8, poisson_ratio: 0.3, density_kg_m3: 2400.0}
      contact: {friction: 0.8, rolling_friction: 0.8, rolling_model: elastic_plastic, rolling_damping_ratio: 0.3,
                damping_model: restitution, restitution: 0.3}
    time_step_s: 1.6e-5  # see config/sand_bin_small.yaml
    impact_speed_m_s: 0.8
    domain_lo_m: [-1.0, -0.8, -0.4]
    domain_hi_m: [1.9, 0.8, 0.8]
    generation_method: hierarchical
    generation: {seed: 1, radius_min_m: 0.005, radius_max_m: 0.007, target_count: 93024}
    consolidation: {max_time_s: 1.5}
    # A grain pinched at the wheel's edge (the seed's 2 MPa wheel takes grains a third of their radius
    # deep and gives the energy back when one slips out) can be thrown clear of the domain: it is
    # removed and counted (the pass log's "removed" count) instead of stopping the pass.
    # A grain the sand presses into the soft wheel past 95 % of its radius is about to go through its
    # skin (past 100 % the contact turns round and shoots it inside the closed wheel, where it stays):
    # it is removed and counted too. Not at the engine's default 0.5: under the 1295 N load hundreds of
    # grains pass 50 % in the 2 MPa wheel and come out again (removing them, measured on the seed bin,
    # took 695 grains from under the wheel and let it sink 38 mm).
    guards: {max_overlap_fraction: 0.35, max_surface_overlap_fraction: 0.95, remove_escaped: true}
    active_region: {enabled: true, behind_m: 0.3, ahead_m: 0.5}
    # The neighbour list's skin and sleeping as in config/sand_bin_small.yaml.
    skin_m: 0.002
    sleep: {enabled: true, speed_m_s: 0.002, wake_speed_m_s: 0.02, rest_steps: 2000, wake_distance_m: 0.05}
integrator:
  time_step_s: 1.6e-5
