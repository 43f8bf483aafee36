# The paper's 8x8 follows the heavy heavy-duty diesel truck cruise cycle (HHDDT cruise) on a straight road (docs/model.md §7.1);
# summary.json's drive_quality gives the SAE J2951 ratings and the time outside the EPA band.
vehicle: ../vehicles/paper-8x8.yaml
driver: { type: trace, file: ../cycles/hhddt-cruise.csv }
environment: { ambient_c: 25 }
solver: { rtol: 1.0e-6, atol: 1.0e-8, frame_s: 0.01 }
output: { rate_hz: 10 }
