"""iwdsim.run: the files of `iwdsim run`, byte for byte, and its figures."""

import json
import os

import numpy as np
import pytest

import iwdsim
from conftest import PAPER, REPO, SHORT, set_args

WALL = ("wall_s", "realtime_factor")


def without_wall(summary):
    s = json.loads(json.dumps(summary))
    for k in WALL:
        s["solver"].pop(k, None)
    return s


@pytest.fixture(scope="module")
def cli_run(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "run"
    cli("run", PAPER, "-o", out, *set_args(SHORT))
    return out


def test_run_writes_the_folder_of_the_cli(cli_run, tmp_path):
    out = tmp_path / "py"
    r = iwdsim.run(iwdsim.load_scenario(PAPER, overrides=SHORT), out=out)
    assert r.out == os.fspath(out)
    names = sorted(os.listdir(out))
    assert names == sorted(os.listdir(cli_run))
    for f in ("timeseries.csv", "route.csv", "requirements.csv"):
        assert (out / f).read_bytes() == (cli_run / f).read_bytes(), f
    ours = json.loads((out / "summary.json").read_text())
    theirs = json.loads((cli_run / "summary.json").read_text())
    assert without_wall(ours) == without_wall(theirs)
    m1 = json.loads((out / "manifest.json").read_text())
    m2 = json.loads((cli_run / "manifest.json").read_text())
    assert m1["run_id"] == m2["run_id"]
    assert m1["files"]["timeseries.csv"] == m2["files"]["timeseries.csv"]
    assert without_wall(r.summary) == without_wall(theirs)


def test_run_without_folder_gives_the_same_figures_and_timeseries(cli_run):
    r = iwdsim.run(iwdsim.load_scenario(PAPER, overrides=SHORT))
    assert r.out is None
    theirs = json.loads((cli_run / "summary.json").read_text())
    assert without_wall(r.summary) == without_wall(theirs)
    assert r.summary["stop_reason"] == theirs["stop_reason"]
    cols = iwdsim._api.read_csv_columns(cli_run / "timeseries.csv")
    assert list(r.timeseries) == list(cols)
    for k, v in cols.items():
        assert np.array_equal(r.timeseries[k], v), k
    assert r.timeseries["t_s"][0] == 0.0
    assert r.timeseries["s_m"][-1] >= 60.0
    assert "s_m" in r.route and len(r.route["s_m"]) > 60
    assert len(r.requirements) > 0


def test_dataframe_needs_pandas():
    r = iwdsim.Result({"stop_reason": "x"}, timeseries={"t_s": np.zeros(2)})
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError):
            r.dataframe()
    else:
        assert list(r.dataframe().columns) == ["t_s"]


def numerical_failure_scenario():
    # One step per frame at a tolerance that needs many (tests/cli/test_errors.cpp).
    return iwdsim.Scenario.from_dict({
        "vehicle": str(REPO / "vehicles" / "paper-8x8.yaml"),
        "route": {"constant": {"length_m": 1000}},
        "driver": {"type": "open_loop", "h": [[0, 1]]},
        "solver": {"rtol": 1e-10, "atol": 1e-12, "max_steps_per_frame": 1},
        "stop": {"time_s": 5}})


def test_numerical_failure_raises_with_time_state_and_inputs(tmp_path):
    with pytest.raises(iwdsim.NumericalError) as e:
        iwdsim.run(numerical_failure_scenario(), out=tmp_path / "out")
    err = e.value
    assert isinstance(err, ArithmeticError)
    assert err.t_s >= 0.0
    assert err.input["motor_command"] == 1.0
    assert "vx_mps" in err.state and len(err.state["wheel_omega_radps"]) == 8
    assert "numerical failure at t =" in str(err)
    assert not (tmp_path / "out").exists() or not os.listdir(tmp_path / "out")


def test_output_folder_that_may_not_be_replaced_is_an_input_error(tmp_path):
    (tmp_path / "thesis.tex").write_text("mine")
    with pytest.raises(iwdsim.InputError) as e:
        iwdsim.run(iwdsim.load_scenario(PAPER, overrides=SHORT), out=tmp_path)
    assert "did not write" in str(e.value)
    assert (tmp_path / "thesis.tex").read_text() == "mine"
