name: combined pedals
device: "logitech"
steering: { axis: 0, min: -32768, max: 32767, invert: true, dead_zone: 0.05 }
pedals: { axis: 1, min: -32768, max: 32767, dead_zone: 0.1, combined: true }
buttons: { autopilot: 0, pause: 1, rewind: 2, restart: 3, camera: 4, quit: 5 }
