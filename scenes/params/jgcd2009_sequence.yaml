# placeholder until `rotochute calibrate` writes it
include: fitted.yaml
rotor:
  pulses: [[2700, 1.3], [2900, 1.3], [3100, 1.3], [3300, 1.3]]
