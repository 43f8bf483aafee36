"""A per-wheel torque-vectoring controller in Python driving the paper 8x8 round a bend, against
the built-in equal split (docs/python.md, "Per-wheel commands"; docs/model.md §2.2).

Both runs have the same driver: a speed controller on the single motor command h, and the
steering wheel held at the bend's kinematic estimate (steering ratio x an effective wheelbase of
6 m x the curvature), which is not the angle the 8x8 needs (its slip angles and the patches'
turning resistance, docs/model.md §3.4, are not in the estimate). The equal split gives every
motor h and the vehicle leaves the bend. Torque vectoring gives the right wheels h + d and the
left ones h - d, d proportional to the yaw-rate error against the bend's kinematic yaw rate
v k, so that the wheels' force difference turns the vehicle as the bend does.

  PYTHONPATH=build/release/python /usr/bin/python3 examples/python/torque_vectoring.py \
      [--radius-m 40] [--speed-kmh 30] [--length-m 400] [--gain 30]
"""

import argparse
import math
import sys

import numpy as np

import iwdsim

VEHICLE = "vehicles/paper-8x8.yaml"


def bend_scenario(radius_m, length_m, speed_kmh, mu=0.8, f=0.015):
    """The paper 8x8 on a flat circle of `radius_m` (a constant route turning left), starting at
    `speed_kmh`."""
    return iwdsim.Scenario.from_dict({
        "vehicle": VEHICLE,
        "route": {"constant": {"length_m": length_m, "mu": mu, "f": f, "grade": 0,
                               "curvature_per_m": 1.0 / radius_m}},
        "driver": {"type": "open_loop"},  # replaced by the Python driver
        "initial": {"speed_kmh": speed_kmh},
        "stop": {"distance_m": length_m - 20},
        "output": {"rate_hz": 10},
    }, base_dir=iwdsim.data_dir)


class BendDriver:
    """Holds `speed_kmh` round the circle of `radius_m` (centre at (0, R): the route starts at
    the origin heading along x and turns left), the steering wheel at the kinematic estimate plus
    `k_y` [1/m] on the offset from the circle and `k_psi` on the heading error (0, 0: a fixed
    angle). With `vectoring` a gain [1/(rad/s)] on the yaw-rate error moves torque between the
    left and right wheels."""

    def __init__(self, radius_m, speed_kmh, vectoring=0.0, k_y=0.0, k_psi=0.0):
        self.r_m = radius_m
        self.k_y, self.k_psi = k_y, k_psi
        self.v_ref = speed_kmh / 3.6
        self.k_tv = vectoring
        self.yaw_error = []     # r_ref - r [rad/s], every frame after the first second
        self.offset = []        # distance from the circle [m], + inside

    def input(self, obs):
        st = obs["state"]
        v, r = st["speed_mps"], st["yaw_rate_radps"]
        x, y, yaw = st["x_m"], st["y_m"], st["yaw_rad"]
        k = obs["route"]["curvature_per_m"]
        # Where the vehicle is against the circle: the path's heading at the nearest point, and
        # the offset towards the centre.
        theta = math.atan2(x, self.r_m - y)
        inside = self.r_m - math.hypot(x, y - self.r_m)
        heading_err = math.remainder(yaw - theta, 2 * math.pi)
        # The steering wheel (its ratio is 10 on the paper 8x8): the kinematic estimate, a mean
        # road-wheel angle of an effective wheelbase over the radius, and any feedback.
        steer = 10.0 * (6.0 * k - self.k_y * inside - self.k_psi * heading_err)
        h = float(np.clip(0.4 * (self.v_ref - v), -1.0, 1.0))
        cmd = {"steer_wheel_rad": float(np.clip(steer, -20.0, 20.0))}
        r_ref = v * k
        if obs["t_s"] > 1.0:
            self.yaw_error.append(r_ref - r)
            self.offset.append(inside)
        if self.k_tv == 0.0:
            cmd["motor_command"] = h
            return cmd
        d = self.k_tv * (r_ref - r)
        d = float(np.clip(d, -0.5, 0.5))
        # Wheels in the order 1L, 1R, 2L, 2R, ...: more on the right turns the vehicle left.
        wheels = []
        for name in obs["wheels"]:
            hi = h + d if name.endswith("R") else h - d
            wheels.append(float(np.clip(hi, -1.0, 1.0)))
        cmd["wheel_commands"] = wheels
        return cmd


def drive(radius_m, speed_kmh, length_m, vectoring, **gains):
    """One run round the bend: the driver (with its records) and the run's Result."""
    s = bend_scenario(radius_m, length_m, speed_kmh)
    d = BendDriver(radius_m, speed_kmh, vectoring, **gains)
    result = iwdsim.run(s, driver=d)
    return d, result


def figures(d):
    e = np.asarray(d.yaw_error)
    return {
        "rms_yaw_rate_error_radps": float(np.sqrt(np.mean(e * e))),
        "max_abs_offset_m": float(np.max(np.abs(d.offset))),
    }


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--radius-m", type=float, default=40.0)
    p.add_argument("--speed-kmh", type=float, default=30.0)
    p.add_argument("--length-m", type=float, default=400.0)
    p.add_argument("--gain", type=float, default=30.0, help="vectoring gain [1/(rad/s)]")
    a = p.parse_args(argv)
    rows = []
    for name, gain in (("equal split", 0.0), ("torque vectoring", a.gain)):
        d, r = drive(a.radius_m, a.speed_kmh, a.length_m, gain)
        f = figures(d)
        f["energy_kwh_per_km"] = r.summary["energy"]["kwh_per_km"]
        rows.append((name, f))
    print(f"the paper 8x8 round a {a.radius_m:g} m bend at {a.speed_kmh:g} km/h")
    print(f"{'':18s} {'rms yaw-rate error':>18s} {'largest offset':>15s} {'kWh/km':>8s}")
    for name, f in rows:
        print(f"{name:18s} {f['rms_yaw_rate_error_radps']:12.5f} rad/s "
              f"{f['max_abs_offset_m']:13.3f} m {f['energy_kwh_per_km']:8.4f}")
    return rows


if __name__ == "__main__":
    main(sys.argv[1:])
