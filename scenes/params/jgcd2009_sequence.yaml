# The 2009 hop sequence (CALIBRATION.md B4): rotor speeds not published.
# Written by `rotochute calibrate`: each speed found by Brent's method so
# that the hop's max altitude is 1.07, 1.83, 2.55, 3.11 m, with the
# validation hop's pulse width (1.41854 s).
include: fitted.yaml
rotor:
  pulses: [[2615.9, 1.41854], [2801.0, 1.41854], [2976.0, 1.41854], [3116.6, 1.41854]]
