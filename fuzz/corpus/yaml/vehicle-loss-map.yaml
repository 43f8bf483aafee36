# A two-axle 4x4 truck with one motor per wheel: exercises the generality of the model
# (two axles, the textbook load split, front-axle Ackermann steering). Engineering estimates.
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
      torque_nm: [0, 1000]
      speed_rpm: [0, 4000]
      loss_w: [[300, 900], [2000, 4000]]
gear:
  ratio: 12
  efficiency: 0.97
steering:
  ratio: 18                    # pole on the rear axle (the only non-steered axle)
aero: { cda_m2: 5.0 }
