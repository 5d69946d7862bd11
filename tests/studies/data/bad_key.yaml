base: ../../../scenes/system1.yaml
sweep:
  rotor.speed_rpm: [2500, 3500]
  rotor.no_such_key: [1, 2]
