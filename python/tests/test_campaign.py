"""iwdsim.campaign: the files of `iwdsim campaign`, whatever the number of threads."""

import json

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
