# Solver benchmark (docs/performance.md): the paper 8x8 open loop on a constant road for 200 s —
# accelerate, part throttle, regenerative braking, steer both ways — with the default solver
# settings and no timeseries, so that the run loop and the whole process measure the integrator.
vehicle: ../../vehicles/paper-8x8.yaml
route: { constant: { length_m: 20000, mu: 0.8, f: 0.02, grade: 0 } }
driver:
  type: open_loop
  h: [[0, 1], [20, 1], [21, 0.3], [60, 0.3], [61, -0.5], [70, -0.5], [71, 0.8], [200, 0.8]]
  steer_wheel_rad: [[0, 0], [25, 0], [27, 1.5], [40, 1.5], [42, -1.5], [55, -1.5], [57, 0], [100, 0], [102, 0.8], [200, 0.8]]
solver: { rtol: 1.0e-6, atol: 1.0e-8, frame_s: 0.01 }
stop: { time_s: 200 }
output: { rate_hz: 0 }
