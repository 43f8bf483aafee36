# The 4x4 truck driven by the inputs recorded in rec.csv, for 1 s.
vehicle: ../vehicles/truck-4x4.yaml
route: { constant: { length_m: 500 } }
driver: { type: replay, file: rec.csv }
stop: { time_s: 1 }
