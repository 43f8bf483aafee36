# The 4x4 truck follows the speed trace trace.csv (2 s) on a straight road.
vehicle: ../vehicles/truck-4x4.yaml
driver: { type: trace, file: trace.csv }
solver: { frame_s: 0.01 }
output: { rate_hz: 10 }
