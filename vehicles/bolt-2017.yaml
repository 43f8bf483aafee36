# The 2017 Chevrolet Bolt with the parameters of NREL FASTSim's vehicle database row
# "2017 CHEVROLET Bolt", for the cross-check of docs/validation.md ("Cross-check against
# FASTSim"). Every number is FASTSim's or the manufacturer's data sheet's, or a stated estimate
# (marked "estimate", with its sensitivity in docs/validation.md); none was adjusted towards a
# result. FASTSim's one front motor of 150 kW / 360 N·m (data sheet) is two front-wheel motors of
# half its power and torque each.
name: bolt-2017
# FASTSim's test mass as given (glider 648, cargo 136, transmission 114 kg and 1.4 × (motor 146.6 +
# battery 435 kg) sum to 1712.2 kg; the row's 1757.8 kg counts more than these; docs/validation.md).
mass_kg: 1757.8
# Estimate: m · a · b, the two-point-mass yaw inertia of the axle loads (a = 0.78 m, b = 1.82 m).
yaw_inertia_kgm2: 2495
cg_x_from_rear_m: 1.82          # drive (front) axle weight fraction 0.7 of the 2.6 m wheelbase
cg_height_m: 0.44
wheel_inertia_kgm2: 0.815       # FASTSim: per wheel, 4 wheels
axles:
  # Track 1.5 m: estimate. Brakes: estimates for a 1.8 t car (the trace driver brakes by
  # regeneration first).
  - { x_from_rear_m: 2.6, track_m: 1.5, steered: true, max_steer_deg: 35, driven: true,
      brake_max_torque_nm: 2000 }
  - { x_from_rear_m: 0.0, track_m: 1.5, steered: false, driven: false,
      brake_max_torque_nm: 1000 }
tyre:
  rolling_radius_m: 0.336       # FASTSim wheelRadiusM
  width_m: 0.215                # 215/50 R17 (informative)
  # Estimates for a passenger-car tyre: contact patch 0.15 m, and σ0 = μ / (C_x / F_z) with a
  # longitudinal slip stiffness of 17 per unit load and μ 0.7.
  patch_length_m: 0.15
  sigma0: 0.04
motor:
  max_torque_nm: 180            # data sheet 360 N·m, half per front wheel
  max_power_kw: 75              # FASTSim maxMotorKw 150, half per front wheel
  # Published top speed 146 km/h: 146/3.6 / 0.336 m · 7.05 = 851 rad/s at the motor.
  max_speed_rpm: 8128
  rotor_inertia_kgm2: 0         # FASTSim counts no rotor inertia (its wheel inertia is all)
  loss:
    # FASTSim's efficiency for a motor above 75 kW (its large-motor curve) shifted by +0.01 so
    # that its maximum is 0.95, against the output-power fraction of the rated power.
    efficiency_map:
      power_fraction: [0, 0.02, 0.04, 0.06, 0.08, 0.10, 0.20, 0.40, 0.60, 0.80, 1.0]
      efficiency: [0.84, 0.86, 0.88, 0.90, 0.91, 0.92, 0.94, 0.95, 0.95, 0.94, 0.93]
gear:
  ratio: 7.05                   # data sheet: single reduction
  efficiency: 0.98              # FASTSim transEff
steering:
  ratio: 15                     # estimate (steering plays no part on the straight cycle road)
aero:
  cda_m2: 0.82505               # FASTSim dragCoef 0.29 · frontalAreaM2 2.845
  air_density_kgpm3: 1.2        # FASTSim airDensityKgPerM3
cooling:
  enabled: false                # FASTSim has no cooling loop
battery:
  capacity_kwh: 60              # FASTSim maxEssKwh
  soc_initial: 0.98             # FASTSim starts an electric vehicle's cycle full (maxSoc)
  soc_min: 0.05
  soc_max: 0.98
  max_discharge_power_kw: 160   # FASTSim maxEssKw, both ways
  max_charge_power_kw: 160
  loss_model: round_trip
  round_trip_efficiency: 0.97   # FASTSim essRoundTripEff
  auxiliary_power_kw: 0.25      # FASTSim auxKw
