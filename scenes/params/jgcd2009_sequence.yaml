# The 2009 hop sequence (CALIBRATION.md B4): rotor speeds not published.
# Written by `rotochute calibrate`: each speed found by Brent's method so
# that the hop's max altitude is 1.07, 1.83, 2.55, 3.11 m, with the
# validation hop's pulse width (1.44026 s).
include: fitted.yaml
rotor:
  pulses: [[2613.2, 1.44026], [2796.9, 1.44026], [2970.2, 1.44026], [3108.9, 1.44026]]
