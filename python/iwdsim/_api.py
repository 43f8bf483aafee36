"""The functions and classes of the package iwdsim (docs/python.md), over the extension _iwdsim."""

import csv
import json
import os
import tempfile
from pathlib import Path

import numpy as np

from . import _iwdsim


def _overrides(overrides):
    if overrides is None:
        return {}
    if not isinstance(overrides, dict):
        raise TypeError("overrides: found %r; allowed a dict {KEY.PATH: value} as --set takes"
                        % (overrides,))
    return overrides


def load_scenario(path, overrides=None, seed=None):
    """Reads and validates the scenario file `path` as `iwdsim run` does; `overrides` are the
    --set key paths ({"stop.distance_m": 100}); `seed` replaces the route's seed (--seed).
    Raises InputError with every problem found."""
    return _iwdsim._load_scenario(os.fspath(path), _overrides(overrides), seed)


def _scenario_from_dict(d, base_dir=None, overrides=None, name="<dict>"):
    """A scenario from a dict of the scenario file's keys; relative paths in it (the vehicle, a
    route or replay file) are resolved against `base_dir` (default: the working folder).
    Problems are told with `name` as the file (JSON lines, as the dict is written)."""
    if not isinstance(d, dict):
        raise TypeError("Scenario.from_dict: found %r; allowed a dict" % (d,))
    text = json.dumps(d, indent=1)  # JSON is YAML (flow style): one key per line
    base = os.fspath(base_dir) if base_dir is not None else os.getcwd()
    return _iwdsim._scenario_from_text(text, name, base, _overrides(overrides))


_iwdsim.Scenario.from_dict = staticmethod(_scenario_from_dict)


def _as_scenario(scenario):
    if isinstance(scenario, _iwdsim.Scenario):
        return scenario
    if isinstance(scenario, dict):
        return _scenario_from_dict(scenario)
    return load_scenario(scenario)


def _cell(text):
    if text == "":
        return float("nan")
    return float(text)


def read_csv_columns(path):
    """A CSV file of iwdsim's as {column: NumPy array}, float where every cell is a number (an
    empty cell NaN), else strings."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    head, body = rows[0], rows[1:]
    out = {}
    for k, name in enumerate(head):
        cells = [r[k] for r in body]
        try:
            out[name] = np.array([_cell(c) for c in cells], dtype=float)
        except ValueError:
            out[name] = np.array(cells, dtype=object)
    return out


class Result:
    """What a run gives: `summary` (summary.json as a dict), `timeseries` ({column: array}, empty
    with output.rate_hz 0), `requirements` and `route` ({column: array}), `warnings` (the run's
    own checks that failed) and `out` (the result folder, or None for a run without one)."""

    def __init__(self, summary, warnings=(), timeseries=None, requirements=None, route=None,
                 out=None):
        self.summary = summary
        self.warnings = list(warnings)
        self.timeseries = timeseries or {}
        self.requirements = requirements or {}
        self.route = route or {}
        self.out = out

    @classmethod
    def _from_folder(cls, folder, warnings, out):
        folder = Path(folder)
        with open(folder / "summary.json") as f:
            summary = json.load(f)
        ts = folder / "timeseries.csv"
        return cls(summary, warnings,
                   read_csv_columns(ts) if ts.exists() else {},
                   read_csv_columns(folder / "requirements.csv"),
                   read_csv_columns(folder / "route.csv"), out)

    def dataframe(self):
        """The timeseries as a pandas DataFrame (needs pandas, which iwdsim does not)."""
        import pandas  # noqa: PLC0415 (optional)
        return pandas.DataFrame(self.timeseries)

    def __repr__(self):
        s = self.summary
        return "<iwdsim.Result %s: %s after %.1f s, %.1f m>" % (
            s.get("scenario"), s.get("stop_reason"), s.get("duration_s", 0.0),
            s.get("distance_m", 0.0))


def run(scenario, out=None, driver=None, report=True):
    """Runs `scenario` (a Scenario, a file path or a dict) in batch, as `iwdsim run` does. With
    `out`, writes the result folder there exactly as `iwdsim run -o OUT` writes it; without, in a
    temporary folder removed once read. `driver`: an object with input(observation) that drives
    instead of the scenario's driver. Returns a Result."""
    s = _as_scenario(scenario)
    if out is not None:
        r = _iwdsim._run(s, os.fspath(out), driver, report)
        return Result._from_folder(out, r["warnings"], os.fspath(out))
    with tempfile.TemporaryDirectory(prefix="iwdsim-run-") as tmp:
        folder = os.path.join(tmp, "run")
        r = _iwdsim._run(s, folder, driver, False)
        return Result._from_folder(folder, r["warnings"], None)


class Session(_iwdsim._Session):
    """One vehicle on one route with one driver, stepped a frame at a time (sim::Session).

    Session(scenario, driver=None, out=None): `driver` an object with input(observation) (else
    the scenario's driver); `out` a result folder that finish() writes as `iwdsim run` does (its
    timeseries recorded from the first frame)."""

    def __init__(self, scenario, driver=None, out=None):
        super().__init__(_as_scenario(scenario), driver,
                         None if out is None else os.fspath(out))
        self._out = None if out is None else os.fspath(out)

    def finish(self):
        """Ends the run and returns its Result; with `out`, the first finish() writes the result
        folder (later ones, after a restore, give the summary only)."""
        first = self._out is not None and not self._committed
        r = self._finish()
        if first:
            return Result._from_folder(self._out, r["warnings"], self._out)
        return Result(r["summary"], r["warnings"])


class CampaignResult:
    """What a campaign gives: `statistics` (campaign.json as a dict), `jobs` (campaign.csv, one
    row per job, as {column: array}) and `out` (the campaign folder, or None)."""

    def __init__(self, statistics, jobs, out):
        self.statistics = statistics
        self.jobs = jobs
        self.out = out

    @classmethod
    def _from_folder(cls, folder, out):
        folder = Path(folder)
        with open(folder / "campaign.json") as f:
            statistics = json.load(f)
        return cls(statistics, read_csv_columns(folder / "campaign.csv"), out)


def _plan_file(plan, base_dir, tmp):
    """A plan dict as a file in `tmp`, its base scenario made absolute against `base_dir`."""
    d = dict(plan)
    base = Path(base_dir) if base_dir is not None else Path.cwd()
    if isinstance(d.get("scenario"), str):
        d["scenario"] = str((base / d["scenario"]).resolve())
    path = os.path.join(tmp, "plan.yaml")
    with open(path, "w") as f:
        f.write(json.dumps(d, indent=1) + "\n")
    return path


def _job_rows(jobs):
    """The rows of a job table ({column: array}) as dicts {column: value}, in job order."""
    n = len(next(iter(jobs.values()))) if jobs else 0
    return [{k: (float(v[i]) if v.dtype == float else v[i]) for k, v in jobs.items()}
            for i in range(n)]


def campaign(plan, jobs=1, out=None, base_dir=None, keep_runs=False, driver=None,
             objective=None):
    """Runs a campaign plan (a file path, or a dict of the plan file's keys whose `scenario` is
    relative to `base_dir`, default the working folder) on `jobs` threads, as `iwdsim campaign
    PLAN -o OUT -j JOBS` does, with the GIL released while the jobs run. Without `out`, in a
    temporary folder removed once read.

    `driver`: a callable (a class, a function) called once per job with the job's Scenario, under
    the GIL on the job's thread, returning that job's own driver (an object with
    input(observation)), which drives instead of the scenario's. The folder records
    "python NAME" (NAME the callable's __name__) and is resumed only with a driver of that name.
    `objective`: a callable called after the jobs, in job order, with each job's row of
    campaign.csv as a dict {column: value}, returning a number; the values are
    `jobs["objective"]`. Returns a CampaignResult."""
    if objective is not None and not callable(objective):
        raise TypeError("objective: found %r; allowed a callable taking a job's row (a dict) "
                        "and returning a number" % (objective,))
    with tempfile.TemporaryDirectory(prefix="iwdsim-campaign-") as tmp:
        path = _plan_file(plan, base_dir, tmp) if isinstance(plan, dict) else os.fspath(plan)
        folder = os.fspath(out) if out is not None else os.path.join(tmp, "campaign")
        _iwdsim._campaign(path, folder, int(jobs), bool(keep_runs), driver)
        result = CampaignResult._from_folder(folder, None if out is None else folder)
    if objective is not None:
        result.jobs["objective"] = np.array(
            [float(objective(row)) for row in _job_rows(result.jobs)], dtype=float)
    return result
