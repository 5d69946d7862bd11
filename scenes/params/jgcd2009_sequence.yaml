# The 2009 hop sequence (CALIBRATION.md B4): rotor speeds not published.
# Written by `rotochute calibrate`: each speed found by Brent's method so
# that the hop's max altitude is 1.07, 1.83, 2.55, 3.11 m, with the
# validation hop's pulse width (1.44188 s).
include: fitted.yaml
rotor:
  pulses: [[2610.1, 1.44188], [2792.4, 1.44188], [2964.3, 1.44188], [3101.9, 1.44188]]
