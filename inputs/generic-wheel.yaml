# Generic steering wheel and pedals: the map `iwdsim drive --input wheel` uses when none is given
# (built into src/input/input_map.cpp as generic_wheel_map(); a test keeps the two equal).
#
# To fit your wheel, copy this file and check each number with `iwdsim devices --watch`: turn
# the wheel and press each pedal, and read which axis moves and what it reads at each end
# (docs/input.md, Making a map). Every key is described there.
name: generic wheel

# Part of the device's name that picks it among several joysticks (case-insensitive); "" or
# absent: the first device SDL calls a wheel, else the first joystick without a gamepad mapping.
device: ""

steering:
  axis: 0                 # SDL joystick axis of the wheel
  min: -32768             # raw value at full left lock
  max: 32767              # raw value at full right lock
  invert: false           # true if turning right reads towards min
  dead_zone: 0            # share of the half travel around the centre read as straight ahead
  lock_to_lock_deg: 900   # the wheel's rotation as its driver is set; the angle is taken 1:1 as
                          # the vehicle's steering-wheel angle

throttle:                 # accelerator pedal
  axis: 1
  min: -32768             # raw value with the pedal released
  max: 32767              # raw value with the pedal fully down
  invert: false           # true if the released pedal reads max (many wheels do)
  dead_zone: 0            # share of the travel at rest read as released

brake:                    # brake pedal: regenerative braking first, friction for the rest
  axis: 2
  min: -32768
  max: 32767
  invert: false
  dead_zone: 0

# One axis for both pedals instead of throttle: and brake: (older wheels' "combined" mode): the
# half towards min is the accelerator, the half towards max the brake.
# pedals: { axis: 1, combined: true, min: -32768, max: 32767, invert: false, dead_zone: 0 }

buttons:                  # SDL joystick button numbers; leave an action out to have no button
  autopilot: 0
  pause: 1
  rewind: 2
  restart: 3
  camera: 4
  quit: 5
