"""The smallest coolant flow [l/min] that keeps the hottest motor outlet over a set of routes at or
below a limit, found with scipy.optimize.brentq over campaigns of iwdsim (docs/python.md).

  PYTHONPATH=build/release/python /usr/bin/python3 examples/python/size_coolant_flow.py \\
      --limit-c 60 --seeds 1 2 3 4 --distance-m 2000

Each evaluation is one campaign of the routes at one flow (the plan's `set:`); the figure is
campaign.csv's max_motor_outlet_c, its largest over the routes. `iwdsim size` does the same
search in C++ with the ensemble statistics of docs/sizing.md; this is the script's version.
"""

import argparse
import sys
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

import iwdsim

REPO = Path(__file__).resolve().parents[2]


def hottest_outlet_c(flow_lpm, scenario, seeds, overrides, jobs=2):
    """The largest max_motor_outlet_c over the routes `seeds` at coolant flow `flow_lpm`, the
    scenario's keys `overrides` set in every job (the plan's `set:`, e.g. its stop)."""
    plan = {"scenario": str(scenario), "seeds": list(seeds),
            "set": {**overrides, "vehicle.cooling.flow_lpm": float(flow_lpm)}}
    return float(np.max(iwdsim.campaign(plan, jobs=jobs).jobs["max_motor_outlet_c"]))


def size_flow(limit_c, scenario, seeds, overrides, low_lpm=5.0, high_lpm=120.0, xtol=0.05):
    """The flow where the hottest outlet meets limit_c, bracketed in [low_lpm, high_lpm]; None
    when the limit is not between the outlets at the two ends."""
    def excess(q):
        return hottest_outlet_c(q, scenario, seeds, overrides) - limit_c

    lo, hi = excess(low_lpm), excess(high_lpm)
    if lo <= 0:
        return low_lpm  # the smallest flow already suffices
    if hi > 0:
        return None  # no flow in the range suffices
    return brentq(excess, low_lpm, high_lpm, xtol=xtol)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default=REPO / "scenarios" / "paper-8x8-soil.yaml")
    p.add_argument("--limit-c", type=float, required=True)
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4])
    p.add_argument("--distance-m", type=float, default=2000.0)
    p.add_argument("--low-lpm", type=float, default=5.0)
    p.add_argument("--high-lpm", type=float, default=120.0)
    a = p.parse_args(argv)
    overrides = {"stop.distance_m": a.distance_m}
    q = size_flow(a.limit_c, a.scenario, a.seeds, overrides, a.low_lpm, a.high_lpm)
    if q is None:
        print("no flow in [%g, %g] l/min keeps the outlets at or below %g °C"
              % (a.low_lpm, a.high_lpm, a.limit_c))
        return 1
    print("coolant flow %.2f l/min: hottest motor outlet %.3f °C (limit %g °C) over seeds %s"
          % (q, hottest_outlet_c(q, a.scenario, a.seeds, overrides), a.limit_c, a.seeds))
    return 0


if __name__ == "__main__":
    sys.exit(main())
