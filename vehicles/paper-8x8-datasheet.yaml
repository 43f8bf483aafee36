# The 8x8 of Kotiev et al., Table 1, with the decisions of docs/model.md §9, its motor read from
# the datasheet motors/paper-62kw.yaml (the paper's envelope and loss formula, tabulated).
# Practical units are part of every key name; defaults are listed so that the file is complete.
name: paper-8x8-datasheet
mass_kg: 25000                 # Table 1 gross weight
yaw_inertia_kgm2: 57580        # Table 1 says "around the y-axis"; the planar model needs J_z (docs/model.md §9)
cg_x_from_rear_m: 2.312        # Table 1
cg_height_m: 1.4               # Table 1
wheel_inertia_kgm2: 50         # estimate (docs/model.md §9)
axles:                         # front to rear; x measured ahead of the rear axle (Table 1)
  - { x_from_rear_m: 4.625, track_m: 2.5, steered: true,  max_steer_deg: 35, driven: true }
  - { x_from_rear_m: 3.083, track_m: 2.5, steered: true,  max_steer_deg: 35, driven: true }
  - { x_from_rear_m: 1.542, track_m: 2.5, steered: false, driven: true }
  - { x_from_rear_m: 0.0,   track_m: 2.5, steered: false, driven: true }
tyre:
  rolling_radius_m: 0.63       # Table 1 tyre radius, taken as rolling radius (docs/model.md §9)
  width_m: 0.5                 # Table 1
  patch_length_m: 0.35         # docs/model.md §9 default
  slip_curve: exponential      # docs/model.md §3.2: φ = 1 − exp(−σ/σ0)
  sigma0: 0.08
  v_min_mps: 1.0
  ellipse_ax: 1.0
  ellipse_ay: 1.0
  turning_moment: true         # docs/model.md §3.4
  turning_m0_factor: 0.3
  turning_c: 0.3
motor:                         # the same motor as a datasheet (docs/motors.md)
  datasheet: ../motors/paper-62kw.yaml
  cutoff_ramp_fraction: 0.02   # docs/model.md §2.1
gear:
  ratio: 10                    # not in the paper; 4000 rpm ↔ 95 km/h (docs/model.md §9)
  efficiency: 0.97
slip_limiter: { enabled: true, slip_threshold: 0.15, slip_band: 0.10 }
steering:
  ratio: 10                    # Table 1; pole at the mid-point of axles 3 and 4 (default)
aero: { cda_m2: 6.0, air_density_kgpm3: 1.2 }   # estimates (docs/model.md §9)
cooling:                       # paper eq. (3) and docs/model.md §4 defaults
  enabled: true
  flow_lpm: 40
  volume_motor_l: 1.0
  volume_pipe_41_l: 0.5
  volume_pipe_23_l: 0.5
  volume_radiator_l: 3.0
  coolant_density_kgpm3: 1045
  coolant_cp_jpkgk: 3450
  ua_ref_wpk: 2500
  air_flow_ref_kgps: 2.5
  fan_air_flow_kgps: 2.5
  face_area_m2: 0.6
  ram_factor: 0.3
  air_cp_jpkgk: 1006
  # winding_model: on when the motor datasheet has thermal: (docs/motors.md)
