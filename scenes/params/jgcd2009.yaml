# placeholder until `rotochute calibrate` writes it
include: fitted.yaml
rotor:
  pulse_s: 1.3
