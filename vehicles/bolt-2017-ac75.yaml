# The 2017 Chevrolet Bolt of vehicles/bolt-2017.yaml with a real datasheet motor per front wheel
# in place of FASTSim's 1-D efficiency curve: every other number is that file's (see it for their
# sources). It shows a vehicle naming a motor datasheet (docs/motors.md).
name: bolt-2017-ac75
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
  # Each front wheel's motor is a Westinghouse 75 kW AC induction motor/inverter (NREL ADVISOR
  # MC_AC75, motors/westinghouse-ac75.source.md): 271 N·m S1 to 2000 rpm, 75 kW S1 above, up to
  # 10000 rpm (180 km/h with the 7.05 gear); peak 271 N·m to 4000 rpm. Its loss map includes
  # the inverter.
  datasheet: ../motors/westinghouse-ac75.yaml
  rotor_inertia_kgm2: 0         # the datasheet's inertia is unknown; FASTSim counts none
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
