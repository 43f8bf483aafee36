# The 2017 Chevrolet Bolt with two Westinghouse AC75 datasheet motors (vehicles/bolt-2017-ac75.yaml)
# follows the EPA urban cycle (UDDS) on the road of scenarios/trace-bolt-udds.yaml.
# summary.json's battery.kwh_per_km is the energy at the battery (× 1.609344 for kWh/mi).
vehicle: ../vehicles/bolt-2017-ac75.yaml
route: { constant: { length_m: 40000, mu: 0.7, f: 0.0073, grade: 0 } }
driver: { type: trace, file: ../cycles/udds.csv }
environment: { ambient_c: 25 }
solver: { rtol: 1.0e-6, atol: 1.0e-8, frame_s: 0.01 }
output: { rate_hz: 10 }
