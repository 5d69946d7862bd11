# Tiny study for tests/studies: 2 speeds x 3 batteries, one battery invalid
# (999 mAh is not 250|300|480) so its cases must become error rows.
base: ../../../scenes/system1.yaml
set:
  rotor.pulse_s: 0.5
sweep:
  rotor.speed_rpm: [2500, 3500]
  vehicle.battery_mAh: [250, 300, 999]
collect: [range_m, max_altitude_m]
derived:
  - {name: best_speed, argmax: total_range_m, over: rotor.speed_rpm, per: vehicle.battery_mAh}
