# The vehicle (IM offset: it moves the CG, so it changes the settle) swept
# slowest and the rotor speed (only the pulse) fastest: in case order the
# cases of one vehicle come in a row (test_sweep.c test_settle_order).
base: ../../../scenes/system1.yaml
set:
  rotor.pulse_s: 0.5
sweep:
  vehicle.im_offset_cm: [2, 4, 6]
  rotor.speed_rpm: [2500, 3000]
