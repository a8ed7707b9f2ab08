# The Wong-Reece soil fitted by the virtual bevameter (tools/bevameter) on the small bin's bed
# (config/sand_bin_small.yaml, session 8, 2026-12-15; README, "The virtual bevameter"): plates of 0.05 and
# 0.10 m pressed to 400 kPa (--max-pressure 4e5 --min-sinkage 0.0005) and the annular shear ring
# (r 0.03-0.07 m, 8 grousers 12 mm deep, --ring-depth 0.012) at 10, 25 and 50 kPa: n 0.519, k_c -1.001e5,
# k_phi 6.817e6, c 1948 Pa, phi 33.2 deg, K 3.0 mm. The tool refuses that fit as a soil (k_c < 0: the
# wider plate read stiffer, the bin's floor being closer to it). Used only at the rig wheel's width
# b = 0.15 m, where Bekker's modulus k_c / b + k_phi = 6.150e6 is what matters, k_c is folded into k_phi
# here (same pressure-sinkage curve for this wheel, and no other). The speed-accuracy matrix's
# wong_reece_fitted variant reads this file:
#   scripts/speed_accuracy.py --variants wong_reece_fitted --wong-reece-fit config/wong_reece_bevameter_fit.yaml --reuse
terrain:
  wong_reece:
    soil: custom
    custom:
      n: 0.519266
      k_c: 0.0
      k_phi: 6.149640e+06
      cohesion_pa: 1948.35
      friction_angle_deg: 33.232
      shear_modulus_m: 0.0029815
