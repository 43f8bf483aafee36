# The 4x4 truck, open loop for 1 s along the route of route.csv.
vehicle: ../vehicles/truck-4x4.yaml
route: { file: route.csv }
driver: { type: open_loop, h: [[0, 0.5]] }
stop: { time_s: 1 }
