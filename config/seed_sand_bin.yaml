# The seed's soil bin (Fig. 10): 1500 x 480 x 280 mm of sand, about 93,000 spheres of 5-7 mm, after a
# hard-terrain strip, with the seed's Table 2 contacts (the defaults of terrain.dem). Make its bed once
#   _build/devel/lib/fedem_terramechanics/make_bed --config config/seed_sand_bin.yaml
# The sand modulus is the package's stable default (100 MPa). The seed's own pair, E = 75 GPa with
# dt = 1e-5 s, is twice the Rayleigh time: set youngs_modulus_pa: 7.5e10 and time_step_s: 1.0e-5 and
# the time-step check refuses it with both figures; allow_unstable_time_step: true runs it anyway.
rig:
  initial_x_m: -0.4
terrain:
  model: dem
  rigid: {x_start_m: -0.8, length_m: 0.8, width_m: 0.48, cells_x: 16, cells_y: 4}
  dem:
    bed_file: package://fedem_terramechanics/_out/beds/seed_sand_bin.fedembed
    bin_lo_m: [0.0, -0.24, -0.28]
    bin_hi_m: [1.5, 0.24, 0.0]
    sand:
      material: {youngs_modulus_pa: 1.0e8, poisson_ratio: 0.3, density_kg_m3: 2400.0}
      contact: {friction: 0.5, rolling_friction: 0.1, damping_model: restitution, restitution: 0.3}
    time_step_s: 1.0e-5
    domain_lo_m: [-0.9, -0.4, -0.4]
    domain_hi_m: [1.7, 0.4, 0.8]
    generation_method: hierarchical
    generation: {seed: 1, radius_min_m: 0.005, radius_max_m: 0.007, target_count: 93024}
    consolidation: {max_time_s: 1.5}
integrator:
  time_step_s: 1.0e-5
