vehicle: ../vehicles/truck-4x4.yaml
route: { road: ../roads/gravel.yaml, length_m: 500, seed: 3 }
driver: { type: auto, qualification: expert, max_speed_kmh: 40 }
environment: { ambient_c: 20 }
solver: { rtol: 1.0e-5, atol: 1.0e-7, frame_s: 0.02 }
stop: { convergence: { window_m: 100, tolerance_kmh: 1, min_distance_m: 50, max_distance_m: 400 } }
output: { rate_hz: 25 }
initial: { speed_kmh: 10 }
