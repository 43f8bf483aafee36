"""The motors' operating points of a run over the motor's torque envelope, drawn with matplotlib
into a PNG (docs/python.md).

  PYTHONPATH=build/release/python /usr/bin/python3 examples/python/operating_points.py \\
      scenarios/paper-8x8-soil.yaml -o out/operating-points.png
"""

import argparse
import math
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import iwdsim  # noqa: E402


def operating_points(result):
    """(motor speed [rpm], motor torque [N m]) of every recorded row of every motor."""
    ts = result.timeseries
    speed = [v for k, v in ts.items() if k.startswith("motor_speed_") and k.endswith("_rpm")]
    torque = [v for k, v in ts.items() if k.startswith("motor_torque_") and k.endswith("_nm")]
    return np.concatenate(speed), np.concatenate(torque)


def envelope(scenario, n=400):
    """The envelope's motoring and generating limits [N m] at n speeds up to omega_max [rpm]."""
    w = np.linspace(0.0, scenario.motor_max_speed_radps, n)
    rpm = w * 60.0 / (2.0 * math.pi)
    return rpm, scenario.motor_torque_limit_nm(w), scenario.motor_torque_limit_nm(w, True)


def plot(scenario, result, png):
    rpm, torque = operating_points(result)
    er, up, down = envelope(scenario)
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=100)
    ax.plot(er, up, "k-", label="envelope (motoring)")
    ax.plot(er, -down, "k--", label="envelope (generating)")
    ax.scatter(rpm, torque, s=2, alpha=0.3, label="operating points")
    ax.set_xlabel("motor speed [rpm]")
    ax.set_ylabel("motor torque [N m]")
    ax.set_title(scenario.vehicle_name)
    ax.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)
    # The share of points within the envelope at their own speed (the model keeps them there;
    # the file's ten significant digits round them by at most 5e-10 of their value).
    w = np.abs(rpm) * 2.0 * math.pi / 60.0
    limit = np.where(torque >= 0, scenario.motor_torque_limit_nm(w),
                     scenario.motor_torque_limit_nm(w, True))
    return float(np.mean(np.abs(torque) <= limit * (1 + 1e-8) + 1e-9))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario")
    p.add_argument("-o", "--output", default="operating-points.png")
    p.add_argument("--set", action="append", default=[], metavar="KEY.PATH=VALUE")
    a = p.parse_args(argv)
    overrides = dict(s.split("=", 1) for s in a.set)
    s = iwdsim.load_scenario(a.scenario, overrides=overrides)
    share = plot(s, iwdsim.run(s), a.output)
    print("%s: %.1f %% of the operating points within the motoring envelope"
          % (a.output, 100 * share))
    return 0


if __name__ == "__main__":
    sys.exit(main())
