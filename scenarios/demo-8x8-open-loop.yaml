# Open-loop manoeuvre of the paper's 8x8: full throttle; at 88 km/h a lane change to the left
# (about 3.4 m, one lane) and back; regenerative braking.
vehicle: ../vehicles/paper-8x8.yaml
route: { constant: { length_m: 5000, mu: 0.8, f: 0.015, grade: 0 } }
driver:
  type: open_loop
  h: [[0, 0], [0.5, 1.0], [20, 1.0], [21, 0.3], [40, 0.3], [41, -0.6], [50, -0.6], [51, 0]]
  steer_wheel_rad: [[0, 0], [25, 0], [25.5, 0.55], [26.5, -0.55], [27, 0], [29, 0], [29.5, -0.55], [30.5, 0.55], [31, 0]]
environment: { ambient_c: 40 }
solver: { rtol: 1.0e-6, atol: 1.0e-8, frame_s: 0.01 }
stop: { time_s: 60 }
output: { rate_hz: 50 }
