# The 4x4 truck with a datasheet motor (truck-datasheet.yaml), open loop for 1 s.
vehicle: truck-datasheet.yaml
route: { constant: { length_m: 500 } }
driver: { type: open_loop, h: [[0, 0.5]] }
stop: { time_s: 1 }
