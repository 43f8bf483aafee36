# The 4x4 truck, open loop for 1 s on a route generated from the soil-compacted road (found in
# the scratch folder's roads/: IWDSIM_DATA_DIR).
vehicle: ../vehicles/truck-4x4.yaml
route: { road: soil-compacted, length_m: 500, seed: 1 }
driver: { type: open_loop, h: [[0, 0.5]] }
stop: { time_s: 1 }
