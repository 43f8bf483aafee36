# The 4x4 truck, open loop for 1 s on an OpenDRIVE chain: road 1, junction J (connecting road 10), road 2.
vehicle: ../vehicles/truck-4x4.yaml
route: { opendrive: { file: road.xodr, roads: [1, 2], lane: -1, surface: gravel } }
driver: { type: open_loop, h: [[0, 0.5]] }
stop: { time_s: 1 }
