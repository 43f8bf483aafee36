# The paper's run of scenarios/paper-8x8-soil.yaml with the motor read from its datasheet,
# motors/paper-62kw.yaml (the eq. (2) envelope and the loss formula tabulated; docs/motors.md).
# It matches the formula within 0.1 % on average speed and 0.2 K on peak coolant temperature
# (tests/io/test_motor_file.cpp, PaperDatasheetMatchesTheFormula).
vehicle: ../vehicles/paper-8x8-datasheet.yaml
route: { road: soil-compacted, length_m: 2000, seed: 1 }
driver: { type: auto, qualification: average }
environment: { ambient_c: 40 }
solver: { rtol: 1.0e-6, atol: 1.0e-8, frame_s: 0.01 }
stop: { distance_m: 2000 }
output: { rate_hz: 50 }
