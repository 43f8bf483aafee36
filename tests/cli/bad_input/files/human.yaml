# The 4x4 truck driven by a person with a steering wheel mapped by ../inputs/generic-wheel.yaml.
vehicle: ../vehicles/truck-4x4.yaml
route: { constant: { length_m: 500 } }
driver: { type: human, device: wheel, input_map: ../inputs/generic-wheel.yaml }
stop: { time_s: 1 }
