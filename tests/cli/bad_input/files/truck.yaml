# The 4x4 truck, open loop on a constant road for 1 s: the corpus's quick scenario.
vehicle: ../vehicles/truck-4x4.yaml
route: { constant: { length_m: 500 } }
driver: { type: open_loop, h: [[0, 0.5]] }
stop: { time_s: 1 }
