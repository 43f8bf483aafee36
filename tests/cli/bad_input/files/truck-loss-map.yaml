# vehicles/truck-4x4.yaml with a measured motor loss map (motor.loss.map) instead of the loss
# model's coefficients: torque_nm rows by speed_rpm columns, loss_w [W].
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
  max_torque_nm: 800
  max_power_kw: 60
  max_speed_rpm: 5000
  loss:
    map:
      torque_nm: [0, 400, 800]
      speed_rpm: [0, 2500, 5000]
      loss_w: [[300, 600, 900], [800, 1400, 2200], [2000, 3000, 4000]]
gear:
  ratio: 12
  efficiency: 0.97
steering:
  ratio: 18                    # pole on the rear axle (the only non-steered axle)
aero: { cda_m2: 5.0 }
