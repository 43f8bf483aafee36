"""The module installs no signal handler: Ctrl-C (SIGINT) raises KeyboardInterrupt in Python, in
the middle of a C++ run, a session and a campaign (with a Python driver too), and leaves no
result folder behind."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from conftest import PAPER

CHILD = textwrap.dedent("""
    import os, signal, sys, time
    import iwdsim
    what, out = sys.argv[1], sys.argv[2]
    # 50 km: far longer than the test waits, in any build.
    LONG = {"route.length_m": 50000, "stop.distance_m": 50000}
    print(signal.getsignal(signal.SIGINT) is signal.default_int_handler, flush=True)
    try:
        if what == "run":
            iwdsim.run(iwdsim.load_scenario(sys.argv[3], overrides=LONG), out=out)
        elif what == "campaign":
            iwdsim.campaign({"scenario": sys.argv[3], "seeds": [1, 2], "set": LONG}, jobs=2,
                            out=out)
        elif what == "campaign_python_driver":
            class Crawl:
                def __init__(self, scenario):
                    pass
                def input(self, obs):
                    return {"motor_command": 0.3}
            iwdsim.campaign({"scenario": sys.argv[3], "seeds": [1, 2], "set": LONG}, jobs=2,
                            out=out, driver=Crawl)
        else:
            s = iwdsim.Session(iwdsim.load_scenario(sys.argv[3], overrides=LONG))
            while not s.done:
                s.step()
        print("finished", flush=True)
    except KeyboardInterrupt:
        print("KeyboardInterrupt", flush=True)
        # The next run goes on: the interrupt asked of the checkpoints is forgotten.
        r = iwdsim.run(iwdsim.load_scenario(sys.argv[3], overrides={"stop.distance_m": 5}))
        print("after", r.summary["stop_reason"], flush=True)
""")


@pytest.mark.parametrize("what", ["run", "session", "campaign", "campaign_python_driver"])
def test_sigint_raises_keyboard_interrupt(what, tmp_path):
    out = tmp_path / "out"
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    p = subprocess.Popen([sys.executable, "-c", CHILD, what, str(out), str(PAPER)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    assert p.stdout.readline().strip() == "True"  # Python's own handler, not the CLI's
    time.sleep(2.5)  # into the run (its 50 km take far longer)
    p.send_signal(signal.SIGINT)
    try:
        stdout, stderr = p.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        p.kill()
        raise
    assert p.returncode == 0, stderr
    assert stdout.split("\n")[0] == "KeyboardInterrupt", stdout + stderr
    assert "after distance reached" in stdout
    if what == "run":
        assert not out.exists()
        assert [x.name for x in tmp_path.iterdir()] == []
