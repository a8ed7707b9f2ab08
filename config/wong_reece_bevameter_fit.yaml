# The Wong-Reece soil fitted by the virtual bevameter (tools/bevameter) on the small bin's bed
# (config/sand_bin_small.yaml, 2026-12-15; README, "The virtual bevameter"): n 0.3465, k_c -32,823,
# k_phi 2.1665e6, c 3598 Pa, phi 44.46 deg, K 9.27 mm. The tool refuses that fit as a soil (k_c < 0:
# the wider plate read stiffer, the bin's floor being closer to it). Used only at the rig wheel's width
# b = 0.15 m, where Bekker's modulus k_c / b + k_phi = 1.9477e6 is what matters, k_c is folded into
# k_phi here (same pressure-sinkage curve for this wheel, and no other). The speed-accuracy matrix's
# wong_reece_fitted variant reads this file:
#   scripts/speed_accuracy.py --variants wong_reece_fitted --wong-reece-fit config/wong_reece_bevameter_fit.yaml --reuse
terrain:
  wong_reece:
    soil: custom
    custom:
      n: 0.346524
      k_c: 0.0
      k_phi: 1.947671e+06
      cohesion_pa: 3597.63
      friction_angle_deg: 44.4634
      shear_modulus_m: 0.00927385
