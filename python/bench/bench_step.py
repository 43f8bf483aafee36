"""What stepping from Python costs over stepping in C++ (docs/python.md, "What a step costs"):

  make bench-python          (or: PYTHONPATH=build/release/python /usr/bin/python3 \\
                                  python/bench/bench_step.py [--frames 20000] [--repeats 7])

Every measurement steps the same frames from the same snapshot of one session: the paper 8x8
on a flat road under constant inputs (h = 0.5), given four ways:
  C++        the scenario's open-loop driver, frames stepped by a C++ loop (Session._step_frames)
  step()     the same driver, a Python loop of Session.step()
  step(h)    a Python loop of Session.step(motor_command=0.5)
  driver     a Python driver answering {"motor_command": 0.5}, frames stepped by the C++ loop
The step overheads are the Python loops' time per frame less the C++ loop's. The Python
driver's overhead is its time per frame less the C++ loop's and less its own code's (its
input() called from Python on an observation, as often). Medians of interleaved repeats.
"""

import argparse
import statistics
import sys
import time

import iwdsim

STEP_TARGET_US = 2.0    # Session.step() from Python over the same step in C++
DRIVER_TARGET_US = 3.0  # a Python driver over its own code


def scenario():
    return iwdsim.Scenario.from_dict({
        "vehicle": "vehicles/paper-8x8.yaml",
        "route": {"constant": {"length_m": 1e6, "mu": 0.8, "f": 0.015}},
        "driver": {"type": "open_loop", "h": [[0, 0.5]]},
        "initial": {"speed_kmh": 30},
        "stop": {"time_s": 10000},
        "output": {"rate_hz": 0},
    }, base_dir=iwdsim.data_dir)


class Constant:
    """A Python driver of the same inputs as the scenario's open-loop driver."""

    def input(self, obs):
        return {"motor_command": 0.5}


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--frames", type=int, default=20000)
    p.add_argument("--repeats", type=int, default=7)
    a = p.parse_args(argv)
    n = a.frames
    s = scenario()
    builtin = iwdsim.Session(s)
    builtin._step_frames(200)  # past the start
    snap = builtin.snapshot()
    driven = iwdsim.Session(s, driver=Constant())
    driven._step_frames(200)
    snap_d = driven.snapshot()
    obs = builtin.observation
    own = Constant()

    def cpp():
        builtin.restore(snap)
        assert builtin._step_frames(n) == n

    def py_step():
        builtin.restore(snap)
        step = builtin.step
        for _ in range(n):
            step()

    def py_step_inputs():
        builtin.restore(snap)
        step = builtin.step
        for _ in range(n):
            step(motor_command=0.5)

    def py_driver():
        driven.restore(snap_d)
        assert driven._step_frames(n) == n

    def own_code():
        f = own.input
        for _ in range(n):
            f(obs)

    runs = {"C++": cpp, "step()": py_step, "step(h)": py_step_inputs, "driver": py_driver,
            "driver's own code": own_code}
    times = {k: [] for k in runs}
    for _ in range(a.repeats):
        for k, f in runs.items():
            times[k].append(timed(f) / n * 1e6)
    us = {k: statistics.median(v) for k, v in times.items()}
    print(f"{n} frames x {a.repeats} interleaved repeats, median per frame [us]:")
    for k, v in us.items():
        print(f"  {k:18s} {v:8.3f}")
    step_over = us["step()"] - us["C++"]
    step_in_over = us["step(h)"] - us["C++"]
    driver_over = us["driver"] - us["C++"] - us["driver's own code"]
    ok = True
    for name, v, target in (("Session.step() over C++", step_over, STEP_TARGET_US),
                            ("Session.step(motor_command=...) over C++", step_in_over,
                             STEP_TARGET_US),
                            ("Python driver over C++ and its own code", driver_over,
                             DRIVER_TARGET_US)):
        verdict = "within" if v < target else "ABOVE"
        ok = ok and v < target
        print(f"{name}: {v:.3f} us per frame ({verdict} the target of {target:g} us)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
