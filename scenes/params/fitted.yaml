# Fitted rotor, power and current curves (placeholder values until
# `rotochute calibrate` writes this file; see docs/calibration.md).
rotor:
  thrust_coeff_N_per_rpm2: 1.4e-7
  ge_gain: 0.35
  ge_length: 0.8
  power_coeff_W: 0.6
  power_exp: 3.0
