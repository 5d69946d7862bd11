# The 2009 hop sequence (CALIBRATION.md B4): rotor speeds not published.
# Written by `rotochute calibrate`: each speed found by Brent's method so
# that the hop's max altitude is 1.07, 1.83, 2.55, 3.11 m, with the
# validation hop's pulse width (1.43019 s).
include: fitted.yaml
rotor:
  pulses: [[2615.0, 1.43019], [2801.2, 1.43019], [2976.6, 1.43019], [3116.8, 1.43019]]
