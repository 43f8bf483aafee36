# The 4x4 truck with a motor loss map (truck-loss-map.yaml), open loop for 1 s.
vehicle: truck-loss-map.yaml
route: { constant: { length_m: 500 } }
driver: { type: open_loop, h: [[0, 0.5]] }
stop: { time_s: 1 }
