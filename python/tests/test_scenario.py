"""Scenarios from files and dicts; bad input as InputError with the lines of exit status 2."""

import pytest

import iwdsim
from conftest import DEMO, PAPER, REPO


def test_load_scenario_reads_the_file_and_its_overrides():
    s = iwdsim.load_scenario(PAPER, overrides={"stop.distance_m": 50, "output.rate_hz": 25})
    assert s.file == str(PAPER)
    assert s.driver_type == "auto"
    assert s.output_rate_hz == 25
    assert s.frame_s == 0.01
    assert "distance_m: 50" in s.resolved
    assert s.seed == 1
    assert iwdsim.load_scenario(PAPER, seed=7).seed == 7


def test_bad_override_raises_input_error_with_the_cli_lines(cli):
    with pytest.raises(iwdsim.InputError) as e:
        iwdsim.load_scenario(PAPER, overrides={"vehicle.mass_kg": "heavy", "stop.time_s": -1})
    err = e.value
    assert isinstance(err, ValueError)
    # The same lines as `iwdsim check`/`run` give with --set (exit status 2).
    r = cli("run", PAPER, "-o", "/tmp/iwdsim-pytest-never-written", "--set",
            "vehicle.mass_kg=heavy", "--set", "stop.time_s=-1", check=False)
    assert r.returncode == 2
    assert err.lines == r.stderr.strip().split("\n")
    assert str(err) == r.stderr.strip()
    keys = {d["key_path"] for d in err.diagnostics}
    assert "vehicle.mass_kg" in keys or any("mass_kg" in d["text"] for d in err.diagnostics)
    for d in err.diagnostics:
        assert set(d) == {"file", "line", "column", "key_path", "found", "allowed", "text"}
        assert d["text"].startswith("error: ")


def test_missing_file_is_an_input_error():
    with pytest.raises(iwdsim.InputError) as e:
        iwdsim.load_scenario("nowhere.yaml")
    assert e.value.diagnostics[0]["file"] == "nowhere.yaml"
    assert "found no readable file" in e.value.diagnostics[0]["found"] or e.value.lines


def test_from_dict_is_the_scenario_file_and_tells_keys_at_their_line():
    d = {"vehicle": "../vehicles/paper-8x8.yaml",
         "route": {"constant": {"length_m": 500, "mu": 0.8, "f": 0.015, "grade": 0}},
         "driver": {"type": "open_loop", "h": [[0, 0], [1, 1]]},
         "stop": {"time_s": 2}}
    s = iwdsim.Scenario.from_dict(d, base_dir=REPO / "scenarios")
    assert s.driver_type == "open_loop"
    assert s.file == "<dict>"
    d["stop"] = {"time_s": "soon"}
    d["colour"] = "red"
    with pytest.raises(iwdsim.InputError) as e:
        iwdsim.Scenario.from_dict(d, base_dir=REPO / "scenarios", name="mine")
    lines = e.value.lines
    assert any("mine:" in x and "stop.time_s" in x and "'soon'" in x for x in lines), lines
    assert any("colour" in x for x in lines), lines
    assert all(dg["line"] > 0 for dg in e.value.diagnostics)


def test_from_dict_relative_vehicle_needs_its_base_dir(tmp_path):
    d = {"vehicle": "../vehicles/paper-8x8.yaml", "route": {"constant": {"length_m": 10}},
         "stop": {"time_s": 1}}
    with pytest.raises(iwdsim.InputError):
        iwdsim.Scenario.from_dict(d, base_dir=tmp_path)


def test_demo_scenario_loads():
    assert iwdsim.load_scenario(DEMO).driver_type == "open_loop"
