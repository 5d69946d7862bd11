# 24 short cases for the interrupt / resume test.
base: ../../../scenes/system1.yaml
set:
  rotor.pulse_s: 0.5
sweep:
  rotor.speed_rpm: {from: 2500, to: 3600, step: 100}
  vehicle.im_offset_cm: [2, 4]
