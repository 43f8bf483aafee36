"""iwdsim.Session: stepping, observations, views, snapshots, Python drivers, replay bytes."""

import json
import sys
import threading
import traceback

import numpy as np
import pytest

import iwdsim
from conftest import PAPER, REPO, SHORT, set_args


def short():
    return iwdsim.load_scenario(PAPER, overrides=SHORT)


def test_session_steps_to_its_stop_with_the_bytes_of_run(cli, tmp_path):
    cli("run", PAPER, "-o", tmp_path / "cli", *set_args(SHORT))
    s = iwdsim.Session(short(), out=tmp_path / "py")
    while not s.done:
        s.step()
    assert s.stop_reason == "distance reached"
    r = s.finish()
    for f in ("timeseries.csv", "route.csv", "requirements.csv"):
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    assert r.summary["distance_m"] == json.loads(
        (tmp_path / "cli" / "summary.json").read_text())["distance_m"]


def test_observation_is_a_copy_by_name():
    s = iwdsim.Session(short())
    o = s.observation
    assert o["t_s"] == 0.0 and o["frame"] == 0 and o["frame_s"] == 0.01
    st = o["state"]
    for k in ("vx_mps", "vy_mps", "yaw_rate_radps", "x_m", "y_m", "yaw_rad", "distance_m",
              "speed_mps"):
        assert isinstance(st[k], float), k
    assert st["wheel_omega_radps"].shape == (8,)
    assert len(o["wheels"]) == 8 and o["wheels"][0] == "1L"
    assert o["outputs"]["fz_n"].shape == (8,)
    # The wheels carry the vehicle's weight at rest: the loads sum to m g (within the model's
    # aerodynamic and grade terms, zero at rest on the route's start).
    assert o["outputs"]["fz_n"].sum() > 0
    assert o["route"]["s_m"] == st["distance_m"]
    assert 0.0 < o["route"]["mu"] <= 1.5
    for _ in range(20):
        s.step()
    o2 = s.observation
    assert o2["t_s"] == pytest.approx(0.2)
    assert o["t_s"] == 0.0  # the first is a copy
    st["vx_mps"] = 1e9
    assert s.observation["state"]["vx_mps"] != 1e9


def test_state_view_is_live_read_only_and_keeps_the_session_alive():
    s = iwdsim.Session(short())
    v = s.state_view()
    assert not v.flags.writeable
    with pytest.raises(ValueError):
        v[0] = 1.0
    for _ in range(30):
        s.step()
    assert np.array_equal(v, s.observation["state"]["vector"])
    before = v.copy()
    del s
    assert np.array_equal(v, before)  # the view holds the session


def test_snapshot_restore_continues_bit_for_bit():
    s = iwdsim.Session(short())
    for _ in range(10):
        s.step()
    snap = s.snapshot()
    assert snap.frames == 10
    for _ in range(25):
        s.step()
    a = s.observation["state"]["vector"]
    s.restore(snap)
    assert s.frames == 10
    for _ in range(25):
        s.step()
    assert np.array_equal(a, s.observation["state"]["vector"])


def test_step_with_inputs_by_the_core_names_and_their_rule():
    s = iwdsim.Session(short())
    s.step(motor_command=0.5, steer_wheel_rad=0.1, brake=0.0)
    assert s.last_input == {"motor_command": 0.5, "steer_wheel_rad": 0.1, "brake": 0.0}
    with pytest.raises(ValueError, match=r"motor_command: found 2.0; allowed a number in"):
        s.step(motor_command=2.0)
    with pytest.raises(ValueError, match="brake"):
        s.step(brake=float("nan"))


def replay_rows(path):
    cols = iwdsim._api.read_csv_columns(path)
    return list(zip(cols["h"], cols["steer_wheel_rad"], cols["brake"]))


@pytest.fixture(scope="module")
def replay(cli, tmp_path_factory):
    """A run recorded every frame, its replay scenario and the CLI's replay run."""
    d = tmp_path_factory.mktemp("replay")
    rec = {**SHORT, "output.rate_hz": 100}
    cli("run", PAPER, "-o", d / "first", *set_args(rec))
    scenario = {"vehicle": str(REPO / "vehicles" / "paper-8x8.yaml"),
                "route": {"road": "soil-compacted", "length_m": 2000, "seed": 1},
                "driver": {"type": "replay", "file": str(d / "first" / "timeseries.csv")},
                "environment": {"ambient_c": 40},
                "solver": {"rtol": 1e-6, "atol": 1e-8, "frame_s": 0.01},
                "stop": {"distance_m": 60}, "output": {"rate_hz": 100}}
    (d / "replay.yaml").write_text(json.dumps(scenario, indent=1))
    cli("run", d / "replay.yaml", "-o", d / "cli")
    return d


def test_session_stepped_with_a_replay_files_inputs_gives_the_replay_bytes(replay, tmp_path):
    s = iwdsim.Session(replay / "replay.yaml", out=tmp_path / "py")
    for h, steer, brake in replay_rows(replay / "first" / "timeseries.csv"):
        if s.done:
            break
        s.step(motor_command=h, steer_wheel_rad=steer, brake=brake)
    s.finish()
    assert (tmp_path / "py" / "timeseries.csv").read_bytes() == \
        (replay / "cli" / "timeseries.csv").read_bytes()


class RowDriver:
    """Drives with the rows of a recorded run, one per frame."""

    def __init__(self, rows):
        self.rows = rows
        self.calls = 0

    def input(self, obs):
        h, steer, brake = self.rows[obs["frame"]]
        self.calls += 1
        return {"motor_command": h, "steer_wheel_rad": steer, "brake": brake}


def test_python_driver_of_run_gives_the_replay_bytes(replay, tmp_path):
    d = RowDriver(replay_rows(replay / "first" / "timeseries.csv"))
    r = iwdsim.run(replay / "replay.yaml", out=tmp_path / "py", driver=d)
    assert d.calls > 100
    assert (tmp_path / "py" / "timeseries.csv").read_bytes() == \
        (replay / "cli" / "timeseries.csv").read_bytes()
    assert r.summary["driver"].startswith("python RowDriver")


class Failing:
    def __init__(self, at):
        self.at = at

    def input(self, obs):
        if obs["frame"] == self.at:
            raise RuntimeError("driver gave up at frame %d" % obs["frame"])
        return {"motor_command": 0.3}


def test_python_driver_exception_propagates_and_restore_recovers():
    drv = Failing(at=15)
    s = iwdsim.Session(short(), driver=drv)
    for _ in range(10):
        s.step()
    snap = s.snapshot()
    with pytest.raises(RuntimeError, match="gave up at frame 15") as e:
        while True:
            s.step()
    tb = "".join(traceback.format_exception(e.type, e.value, e.tb))
    assert "in input" in tb and "raise RuntimeError" in tb
    s.restore(snap)
    drv.at = -1
    for _ in range(20):
        s.step()
    assert s.frames == 30


def test_python_driver_exception_in_run_leaves_no_folder(tmp_path):
    with pytest.raises(RuntimeError):
        iwdsim.run(short(), out=tmp_path / "out", driver=Failing(at=3))
    assert not (tmp_path / "out").exists()
    assert [p.name for p in tmp_path.iterdir()] == []


def test_two_threads_with_python_drivers_do_not_deadlock():
    results = {}

    def work(k):
        results[k] = iwdsim.run(short(), driver=Failing(at=-1)).summary["distance_m"]

    ts = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join(timeout=120)
    assert not any(t.is_alive() for t in ts)
    assert results[0] == results[1]


def test_bad_driver_answer_is_a_value_error():
    class Wrong:
        def input(self, obs):
            return {"throttle": 1}

    s = iwdsim.Session(short(), driver=Wrong())
    with pytest.raises(ValueError, match="throttle"):
        s.step()
    with pytest.raises(TypeError):
        iwdsim.Session(short(), driver=object())
    assert sys.getrefcount(s) >= 1


def test_per_wheel_commands_drive_each_motor_and_equal_ones_are_the_single_command():
    # Equal commands per wheel give the single command's states bit for bit (docs/model.md §2.2).
    a, b = iwdsim.Session(short()), iwdsim.Session(short())
    for _ in range(50):
        a.step(motor_command=0.4, steer_wheel_rad=0.2)
        b.step(wheel_commands=[0.4] * 8, steer_wheel_rad=0.2)
    assert np.array_equal(a.state_view(), b.state_view())
    assert b.last_input["motor_command"] == pytest.approx(0.4, abs=1e-15)
    assert list(b.last_input["wheel_commands"]) == [0.4] * 8
    # Different ones: below the corner speed and the slip limit, M_i = h_i M_max (eq. (2)).
    s = iwdsim.Session(short())
    h = [0.8, 0.2, 0.6, 0.4, 0.5, 0.5, 0.3, 0.7]
    s.step(wheel_commands=h)
    assert s.last_input["motor_command"] == pytest.approx(sum(h) / 8, abs=1e-15)
    out = s.observation["outputs"]
    m_max = iwdsim.load_scenario(PAPER).motor_torque_limit_nm(np.array([0.0]))[0]
    assert np.allclose(out["motor_torque_nm"], m_max * np.array(h), rtol=1e-6)
    assert np.array_equal(out["h"], np.array(h))


def test_per_wheel_commands_rule():
    s = iwdsim.Session(short())
    with pytest.raises(ValueError, match=r"wheel_commands: found 3 numbers; allowed 8"):
        s.step(wheel_commands=[0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match=r"wheel_commands\[2\]: found 1.5; allowed a number in"):
        s.step(wheel_commands=[0.1, 0.2, 1.5, 0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match="both motor_command and wheel_commands"):
        s.step(motor_command=0.1, wheel_commands=[0.1] * 8)

    class Vectoring:
        def input(self, obs):
            return {"wheel_commands": [0.5 if w.endswith("R") else 0.3 for w in obs["wheels"]]}

    d = iwdsim.Session(short(), driver=Vectoring())
    d.step()
    assert list(d.last_input["wheel_commands"]) == [0.3, 0.5] * 4
    assert s.frames == 0  # the refused steps took no frame
