# The Wong-Reece soil fitted by the virtual bevameter (tools/bevameter) on the small bin's bed
# (config/sand_bin_small.yaml; docs/model.md, "The bevameter"): plates of 0.05 and
# 0.10 m pressed to 400 kPa and the annular shear ring (r 0.03-0.07 m, 8 grousers 12 mm deep) at 10, 25
# and 50 kPa, written by
#   bevameter --config config/sand_bin_small.yaml --ring-depth 0.012 --max-pressure 4e5 --min-sinkage 0.0005
# The speed-accuracy matrix's wong_reece_fitted variant reads this file:
#   scripts/speed_accuracy.py --variants wong_reece_fitted --wong-reece-fit config/wong_reece_bevameter_fit.yaml --reuse
# c1, c2 and rear_ratio keep the model's defaults (a bevameter does not measure them). k_c held at 0 (unconstrained: -100140; the wider plate read as stiff or stiffer); k_phi is the plates' mean modulus.
terrain:
  wong_reece:
    soil: custom
    custom:
      n: 0.519265
      k_c: 0
      k_phi: 5.31513e+06
      cohesion_pa: 1948.35
      friction_angle_deg: 33.232
      shear_modulus_m: 0.0029815
