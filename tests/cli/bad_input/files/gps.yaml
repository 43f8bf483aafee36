# The 4x4 truck, open loop on the 300 m GPS track track.gpx, 1 s.
vehicle: ../vehicles/truck-4x4.yaml
route: { gps: { file: track.gpx, surface: secondary-paved } }
driver: { type: open_loop, h: [[0, 0.5]] }
stop: { time_s: 1 }
