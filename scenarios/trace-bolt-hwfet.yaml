# The 2017 Chevrolet Bolt (FASTSim's parameters) follows the EPA highway cycle (HWFET) on a constant
# road with FASTSim's rolling resistance 0.0073 and μ 0.7: the cross-check of docs/validation.md.
# summary.json's battery.kwh_per_km is the energy at the battery (× 1.609344 for kWh/mi).
vehicle: ../vehicles/bolt-2017.yaml
route: { constant: { length_m: 40000, mu: 0.7, f: 0.0073, grade: 0 } }
driver: { type: trace, file: ../cycles/hwfet.csv }
environment: { ambient_c: 25 }
solver: { rtol: 1.0e-6, atol: 1.0e-8, frame_s: 0.01 }
output: { rate_hz: 10 }
