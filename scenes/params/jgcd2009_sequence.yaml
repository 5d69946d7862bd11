# The 2009 hop sequence (CALIBRATION.md B4): rotor speeds not published.
# Written by `rotochute calibrate`: each speed found by Brent's method so
# that the hop's max altitude is 1.07, 1.83, 2.55, 3.11 m, with the
# validation hop's pulse width (1.41116 s).
include: fitted.yaml
rotor:
  pulses: [[2615.8, 1.41116], [2805.3, 1.41116], [2984.1, 1.41116], [3127.3, 1.41116]]
