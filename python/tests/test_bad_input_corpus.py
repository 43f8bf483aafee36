"""The CLI's bad-input corpus (tests/cli/bad_input/cases.yaml) from Python: every case that
`iwdsim run` refuses with exit status 2 raises iwdsim.InputError from load_scenario or run, with
the same message lines as the command's stderr (docs/python.md, "Errors").

A case applies when it is a run (`run:`, not a whole `command:`) whose words after the scenario
are only `--set KEY=VALUE` and `--seed N` (what load_scenario's overrides and seed take) and
whose messages are iwdsim's (not the command-line parser's: `parser: true`). Each case is set up
as tests/cli/test_bad_input_corpus.cpp sets it up (tests/cli/bad_input/README.md), twice: once
for the command, once for Python.
"""

import contextlib
import os
import shlex
import shutil
import stat
from pathlib import Path

import pytest
import yaml

import iwdsim
from conftest import REPO

CORPUS = REPO / "tests" / "cli" / "bad_input"
TABLE = yaml.safe_load((CORPUS / "cases.yaml").read_text())
DEFAULT_RUN = TABLE["defaults"]["run"]


def words(case):
    return shlex.split(case.get("run", DEFAULT_RUN))


def python_arguments(ws):
    """(scenario, overrides, seed) of run words, or None when they are not all --set / --seed."""
    overrides, seed, i = {}, None, 1
    while i < len(ws):
        w = ws[i]
        if w in ("--set", "--seed") and i + 1 < len(ws):
            v = ws[i + 1]
            if w == "--set":
                if "=" not in v or v.startswith("="):
                    return None  # the command line's own syntax (test_overrides_and_seed_rule)
                k, _, x = v.partition("=")
                overrides[k] = x
            else:
                try:
                    seed = int(v, 10)
                except ValueError:
                    return None  # not a number: the command line's parser tells it
                if not 0 <= seed <= 2147483647:
                    return None  # told of the command line (test_overrides_and_seed_rule)
            i += 2
        else:
            return None
    return ws[0], overrides, seed


def applies(case):
    if "command" in case or case.get("parser") or case.get("window") or case.get("skip"):
        return False
    if case.get("status", 2) != 2:
        return False
    if case.get("not_root") and os.geteuid() == 0:
        return False
    if any(f.get("rehash") for f in case.get("files", [])):
        return False
    return python_arguments(words(substituted(case, "WORK"))) is not None


def substituted(case, work):
    def sub(x):
        return x.replace("{work}", str(work)).replace("{src}", str(REPO))
    c = dict(case)
    for k in ("run", "command"):
        if k in c:
            c[k] = sub(c[k])
    c["files"] = [{k: (sub(v) if isinstance(v, str) else v) for k, v in f.items()}
                  for f in case.get("files", [])]
    return c


CASES = [c for c in TABLE["cases"] if applies(c)]


@pytest.fixture(scope="module")
def template(tmp_path_factory, cli):
    """The scratch folder every case starts from, and an earlier valid result for `previous`."""
    t = tmp_path_factory.mktemp("corpus") / "work"
    t.mkdir()
    for d in ("vehicles", "roads", "scenarios", "inputs", "motors"):
        if (REPO / d).is_dir():
            shutil.copytree(REPO / d, t / d, symlinks=True)
    shutil.copytree(CORPUS / "files", t / "corpus", symlinks=True)
    prev = t.parent / "previous"
    r = cli("run", REPO / "scenarios" / "paper-8x8-soil.yaml", "--set", "stop.distance_m=5",
            "-o", prev, check=False)
    assert r.returncode == 0, r.stderr
    return t, prev


def write_files(work, files):
    for f in files:
        p = work / f["path"]
        if f.get("dir"):
            p.mkdir(parents=True, exist_ok=True)
        elif f.get("fifo"):
            p.parent.mkdir(parents=True, exist_ok=True)
            if p.exists() or p.is_symlink():
                p.unlink()
            os.mkfifo(p)
        elif "symlink" in f:
            p.parent.mkdir(parents=True, exist_ok=True)
            if p.exists() or p.is_symlink():
                p.unlink()
            p.symlink_to(f["symlink"])
        else:
            p.parent.mkdir(parents=True, exist_ok=True)
            if "text" in f:
                data = f["text"].encode()
            else:
                src = work / f.get("from", f["path"])
                data = src.read_bytes() if src.exists() else b""
                for old, new in f.get("replace", []):
                    assert old.encode() in data, (f["path"], old)
                    data = data.replace(old.encode(), new.encode(), 1)
                data += f.get("append", "").encode()
                data += f.get("repeat", "").encode() * int(f.get("times", 0))
            if p.is_symlink():
                p.unlink()
            p.write_bytes(data)
        if "mode" in f:
            os.chmod(p, int(str(f["mode"]), 8))


def set_up(template, dest, case):
    work = dest / "work"
    shutil.copytree(template[0], work, symlinks=True)
    out = work / case.get("out", "out")
    if case.get("previous"):
        shutil.copytree(template[1], out)
    write_files(work, case["files"])
    return work


@contextlib.contextmanager
def environment(work, case):
    """cwd in work/, IWDSIM_DATA_DIR=work and the case's env, all put back afterwards."""
    saved_env, saved_cwd = dict(os.environ), os.getcwd()
    os.environ["IWDSIM_DATA_DIR"] = str(work)
    for kv in shlex.split(case.get("env", "")):
        k, _, v = kv.partition("=")
        os.environ[k] = v
    os.chdir(work)
    try:
        yield
    finally:
        os.chdir(saved_cwd)
        os.environ.clear()
        os.environ.update(saved_env)


def make_writable(root):
    for d, _, _ in os.walk(root):
        with contextlib.suppress(OSError):
            os.chmod(d, os.stat(d).st_mode | stat.S_IWUSR | stat.S_IXUSR | stat.S_IRUSR)


@pytest.mark.parametrize("case", CASES, ids=[c["name"] for c in CASES])
def test_exit_2_case_raises_input_error_with_the_cli_lines(case, template, cli, tmp_path):
    # The command, then Python, each in the same folder set up afresh (the messages name it).
    c = substituted(case, tmp_path / "work")
    work = set_up(template, tmp_path, c)
    out = shlex.split(c.get("out", "out"))[0]  # a shell word, as the C++ harness reads it
    with environment(work, c):
        r = cli("run", *words(c), "-o", out, check=False)
    assert r.returncode == 2, (r.returncode, r.stderr)
    make_writable(tmp_path)
    shutil.rmtree(work)
    work = set_up(template, tmp_path, c)
    scenario, overrides, seed = python_arguments(words(c))
    with environment(work, c):
        with pytest.raises(iwdsim.InputError) as e:
            iwdsim.run(iwdsim.load_scenario(scenario, overrides=overrides, seed=seed), out=out)
    make_writable(tmp_path)
    assert e.value.lines == r.stderr.strip().split("\n")


def test_the_corpus_has_cases_that_apply():
    # Most of the corpus is runs of files: a rule that excluded them would test nothing.
    assert len(CASES) >= 150, len(CASES)


def test_overrides_and_seed_rule():
    # What the command line tells of its own options (--set =1, --seed 2147483648) load_scenario
    # tells of its arguments: an empty key, a seed outside a route seed's range.
    truck = CORPUS / "files" / "truck.yaml"
    with pytest.raises(iwdsim.InputError, match="found no key"):
        iwdsim.load_scenario(truck, overrides={"": 1})
    for seed in (2147483648, -1):
        with pytest.raises(iwdsim.InputError, match=r"seed: found .*allowed a whole number in \[0, 2147483647\]"):
            iwdsim.load_scenario(truck, seed=seed)
