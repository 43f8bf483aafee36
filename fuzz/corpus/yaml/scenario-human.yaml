vehicle: ../vehicles/truck-4x4.yaml
route: { constant: { length_m: 1000, mu: 0.6, f: 0.02, grade: 0.05, curvature_per_m: 0.01 } }
driver: { type: human, device: wheel, input_map: ../inputs/generic-wheel.yaml }
stop: { distance_m: 900, time_s: 120 }
