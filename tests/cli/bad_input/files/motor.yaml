# A motor datasheet (docs/motors.md) for the truck's 800 N·m / 60 kW / 5000 rpm motors, its
# efficiency map in motor-map.csv beside it.
format: iwdsim-motor-1
name: corpus motor
source: tests/cli/bad_input/files/motor.yaml (made up for the corpus)
data_voltage_v: 400
max_speed_rpm: 5000
rotor_inertia_kgm2: 0.05
peak_torque:
  speed_rpm: [0, 700, 1400, 2500, 5000]
  motoring_nm: [800, 800, 400, 229, 115]
  generating_nm: [700, 700, 400, 229, 115]
continuous_torque:
  speed_rpm: [0, 700, 5000]
  torque_nm: [400, 400, 60]
short_time:
  - { kind: peak_seconds, duration_s: 30, speed_rpm: [0, 5000], torque_nm: [600, 90] }
map:
  values: efficiency
  includes_inverter: true
  file: motor-map.csv
