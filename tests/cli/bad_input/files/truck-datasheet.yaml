# vehicles/truck-4x4.yaml with its motor from the datasheet motor.yaml (docs/motors.md).
name: truck-4x4
mass_kg: 12000
yaw_inertia_kgm2: 30000
cg_x_from_rear_m: 1.8
cg_height_m: 1.2
wheel_inertia_kgm2: 20
axles:
  - { x_from_rear_m: 4.0, track_m: 2.0, steered: true, max_steer_deg: 40, driven: true }
  - { x_from_rear_m: 0.0, track_m: 2.0, steered: false, driven: true }
tyre:
  rolling_radius_m: 0.5
  patch_length_m: 0.3
motor:
  datasheet: motor.yaml
gear:
  ratio: 12
  efficiency: 0.97
steering:
  ratio: 18                    # pole on the rear axle (the only non-steered axle)
aero: { cda_m2: 5.0 }
