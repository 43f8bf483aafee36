"""iwdsim.campaign: the files of `iwdsim campaign`, whatever the number of threads."""

import csv
import faulthandler
import json
import subprocess
import sys
import textwrap
import traceback
from pathlib import Path

import numpy as np
import pytest

import iwdsim
from conftest import PAPER

WALL = ("wall", "elapsed", "realtime", "jobs_per_s")


def strip(x):
    """JSON without the fields that measure wall time (scripts/same-bytes.sh)."""
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if not any(w in k for w in WALL)}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x


def plan(**extra):
    return {"scenario": str(PAPER), "seeds": [1, 2, 3],
            "set": {"stop.distance_m": 40}, **extra}


@pytest.fixture(scope="module")
def cli_campaign(cli, tmp_path_factory):
    d = tmp_path_factory.mktemp("campaign")
    (d / "plan.yaml").write_text(json.dumps(plan(), indent=1) + "\n")
    cli("campaign", d / "plan.yaml", "-o", d / "cli", "-j", 1)
    return d


def test_jobs_2_gives_the_bytes_of_jobs_1_and_of_the_cli(cli_campaign, tmp_path):
    p = cli_campaign / "plan.yaml"
    one = iwdsim.campaign(p, jobs=1, out=tmp_path / "one")
    two = iwdsim.campaign(p, jobs=2, out=tmp_path / "two")
    for f in ("campaign.csv",):
        ref = (cli_campaign / "cli" / f).read_bytes()
        assert (tmp_path / "one" / f).read_bytes() == ref
        assert (tmp_path / "two" / f).read_bytes() == ref
    ref = strip(json.loads((cli_campaign / "cli" / "campaign.json").read_text()))
    assert strip(one.statistics) == ref
    assert strip(two.statistics) == ref
    assert list(one.jobs["job"]) == [0.0, 1.0, 2.0]
    assert list(one.jobs["seed"]) == [1.0, 2.0, 3.0]
    assert set(one.jobs["stop_reason"]) == {"distance reached"}
    for k, v in one.jobs.items():
        if v.dtype == float:
            assert np.array_equal(v, two.jobs[k], equal_nan=True), k


def test_plan_as_a_dict_and_no_folder(cli_campaign):
    r = iwdsim.campaign(plan(), jobs=2)
    assert r.out is None
    assert strip(r.statistics)["design_points"] == strip(
        json.loads((cli_campaign / "cli" / "campaign.json").read_text()))["design_points"]


def test_bad_plan_is_an_input_error(tmp_path):
    with pytest.raises(iwdsim.InputError) as e:
        iwdsim.campaign(plan(seeds="many"), out=tmp_path / "c")
    assert any("seeds" in x for x in e.value.lines)
    with pytest.raises(ValueError):
        iwdsim.campaign(plan(), jobs=0, out=tmp_path / "d")


# --- Campaigns with a Python driver (docs/python.md, "Campaigns" and "The GIL and threads") ---

TARGET_KMH = 10.0


class Cruise:
    """Holds TARGET_KMH: a proportional motor command on the speed error (gain 2 per m/s)."""

    def __init__(self, scenario):
        self.seed = scenario.seed
        self.target_mps = TARGET_KMH / 3.6

    def input(self, obs):
        v = obs["state"]["speed_mps"]
        return {"motor_command": max(-1.0, min(1.0, 2.0 * (self.target_mps - v)))}


def table(path):
    """campaign.csv read here with the csv module: {column: array of floats}, text left out."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]
            if k != "stop_reason" and all(r[k] != "" for r in rows)}


def driven_plan():
    return {"scenario": str(PAPER), "seeds": [1, 2, 3], "set": {"stop.distance_m": 150}}


@pytest.fixture(autouse=True)
def deadlock_guard():
    """A campaign that hangs (a deadlock on the GIL) fails the run with every thread's stack."""
    faulthandler.dump_traceback_later(300, exit=True)
    yield
    faulthandler.cancel_dump_traceback_later()


# jobs=1 and jobs=2 in a child process, so that a deadlock fails this test (its timeout) rather
# than hanging the run.
CHILD = textwrap.dedent("""
    import sys
    sys.path.insert(0, sys.argv[2])
    import iwdsim
    from test_campaign import Cruise, driven_plan
    for jobs in (1, 2):
        iwdsim.campaign(driven_plan(), jobs=jobs, out=sys.argv[1] + "/jobs%d" % jobs,
                        driver=Cruise)
    print("finished", flush=True)
""")


@pytest.fixture(scope="module")
def driven(tmp_path_factory):
    d = tmp_path_factory.mktemp("driven")
    p = subprocess.run([sys.executable, "-c", CHILD, str(d), str(Path(__file__).parent)],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0 and p.stdout == "finished\n", p.stdout + p.stderr
    return d


def test_python_driver_jobs_2_gives_the_bytes_of_jobs_1(driven):
    one, two = driven / "jobs1", driven / "jobs2"
    assert (one / "campaign.csv").read_bytes() == (two / "campaign.csv").read_bytes()
    a, b = (strip(json.loads((x / "campaign.json").read_text())) for x in (one, two))
    assert a == b
    assert a["driver"] == "python Cruise"
    for k in range(3):
        ra, rb = (strip(json.loads((x / "rows" / ("%07d.json" % k)).read_text()))
                  for x in (one, two))
        assert ra == rb
        assert ra["driver"] == "python Cruise"
    assert json.loads((one / "campaign-state.json").read_text())["driver"] == "python Cruise"


def test_python_driver_drives_every_job(driven):
    jobs = table(driven / "jobs1" / "campaign.csv")
    assert "distance reached\n" in (driven / "jobs1" / "campaign.csv").read_text()
    assert np.all(jobs["distance_m"] >= 150)
    # Never above the target (a little overshoot at most), so on average not either; about it,
    # once the start from rest is over (150 m at 10 km/h take 54 s).
    assert np.all(jobs["max_speed_kmh"] < TARGET_KMH * 1.05)
    assert np.all(np.abs(jobs["average_speed_kmh"] - TARGET_KMH) < 1.5)
    assert np.allclose(jobs["average_speed_kmh"],
                       jobs["distance_m"] / jobs["duration_s"] * 3.6, rtol=1e-12)
    own = iwdsim.campaign(driven_plan(), jobs=2).jobs  # the plan's own driver, far faster
    assert np.all(own["average_speed_kmh"] > 2 * TARGET_KMH)


def test_kept_runs_name_the_python_driver(tmp_path):
    one = {**driven_plan(), "seeds": [1], "set": {"stop.distance_m": 50}}
    iwdsim.campaign(one, out=tmp_path / "c", driver=Cruise, keep_runs=True)
    summary = json.loads((tmp_path / "c" / "runs" / "0000000" / "summary.json").read_text())
    assert summary["driver"] == "python Cruise"  # as iwdsim.run(driver=Cruise(...)) says


def test_objective_is_evaluated_per_job_in_job_order(driven):
    # The finished folder is aggregated again (no job runs) and the objective evaluated on it.
    seen = []

    def kwh(row):
        seen.append(row["job"])
        return row["energy_kwh_per_km"] * row["distance_m"] / 1000.0

    c = iwdsim.campaign(driven_plan(), out=driven / "jobs1", driver=Cruise, objective=kwh)
    assert seen == [0.0, 1.0, 2.0]
    t = table(driven / "jobs1" / "campaign.csv")
    assert isinstance(c.jobs["objective"], np.ndarray)
    assert np.array_equal(c.jobs["objective"], t["energy_kwh_per_km"] * t["distance_m"] / 1000.0)
    with pytest.raises(TypeError):
        iwdsim.campaign(driven_plan(), objective=3)


class Flaky(Cruise):
    """Cruise that, while `fail` is set, raises in job 1 (seed 2) after 100 frames."""

    fail = True

    def input(self, obs):
        if Flaky.fail and self.seed == 2 and obs["frame"] == 100:
            raise RuntimeError("flaky on seed 2")
        return super().input(obs)


def test_driver_exception_propagates_and_the_folder_resumes(driven, tmp_path):
    out = tmp_path / "c"
    Flaky.fail = True
    with pytest.raises(RuntimeError, match="flaky on seed 2") as e:
        iwdsim.campaign(driven_plan(), jobs=2, out=out, driver=Flaky)
    assert "input" in [f.name for f in traceback.extract_tb(e.value.__traceback__)]
    rows = sorted(x.name for x in (out / "rows").iterdir())
    assert "0000001.json" not in rows and "0000000.json" in rows
    assert not (out / "campaign.csv").exists()
    Flaky.fail = False
    c = iwdsim.campaign(driven_plan(), jobs=2, out=out, driver=Flaky)
    assert c.statistics["driver"] == "python Flaky"
    # Resumed, the folder holds what an uninterrupted run gives (Flaky drives as Cruise).
    assert (out / "campaign.csv").read_bytes() == (driven / "jobs1" / "campaign.csv").read_bytes()


def test_driver_factory_errors(tmp_path):
    def no_driver(scenario):
        raise LookupError("no driver for seed %d" % scenario.seed)

    with pytest.raises(LookupError, match="no driver for seed 1"):
        iwdsim.campaign(driven_plan(), out=tmp_path / "a", driver=no_driver)
    with pytest.raises(TypeError, match="input"):
        iwdsim.campaign(driven_plan(), out=tmp_path / "b", driver=lambda s: object())
    with pytest.raises(TypeError, match="callable"):
        iwdsim.campaign(driven_plan(), out=tmp_path / "c", driver=3)


def test_a_folder_resumes_only_with_its_driver(driven, cli, tmp_path):
    folder = driven / "jobs2"
    state = (folder / "campaign-state.json").read_bytes()

    class Other(Cruise):
        pass

    for other in (None, Other):
        with pytest.raises(iwdsim.InputError) as e:
            iwdsim.campaign(driven_plan(), out=folder, driver=other)
        assert "the driver 'python Cruise'" in str(e.value)
    (tmp_path / "plan.yaml").write_text(json.dumps(driven_plan(), indent=1) + "\n")
    p = cli("campaign", tmp_path / "plan.yaml", "-o", folder, check=False)
    assert p.returncode == 2 and "python Cruise" in p.stderr, p.stderr
    assert (folder / "campaign-state.json").read_bytes() == state
    # And a folder of the scenario's driver takes no Python driver.
    cli("campaign", tmp_path / "plan.yaml", "-o", tmp_path / "cli")
    with pytest.raises(iwdsim.InputError, match="the scenario's driver"):
        iwdsim.campaign(driven_plan(), out=tmp_path / "cli", driver=Cruise)
