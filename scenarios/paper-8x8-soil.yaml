# The paper's experiment (Kotiev et al.): the Table 1 8x8 on a typical 2 km traffic-compacted
# soil road, average driver, coolant flow 40 l/min, ambient 40 °C.
vehicle: ../vehicles/paper-8x8.yaml
route: { road: soil-compacted, length_m: 2000, seed: 1 }
driver: { type: auto, qualification: average }
environment: { ambient_c: 40 }
solver: { rtol: 1.0e-6, atol: 1.0e-8, frame_s: 0.01 }
stop: { distance_m: 2000 }
output: { rate_hz: 50 }
