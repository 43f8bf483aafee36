"""Where the package finds the road presets: the build tree and an install (cmake --install)."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import iwdsim
from conftest import REPO


def test_build_tree_finds_the_source_trees_presets():
    # The build tree is inside the source tree: the first folder above the package with roads/.
    assert (Path(iwdsim.data_dir) / "roads" / "soil-compacted.yaml").is_file()
    assert os.environ["IWDSIM_DATA_DIR"] == iwdsim.data_dir
    assert Path(iwdsim.data_dir).resolve() == REPO.resolve()


def test_install_layout_finds_its_own_presets(tmp_path):
    build = Path(iwdsim.__file__).resolve().parents[2]
    if not (build / "cmake_install.cmake").is_file():
        pytest.skip("the package is not in a build tree")
    cmake = shutil.which("cmake")
    assert cmake, "cmake is needed to install"
    prefix = tmp_path / "prefix"
    subprocess.run([cmake, "--install", str(build), "--prefix", str(prefix)], check=True,
                   capture_output=True)
    site = prefix / "lib" / "python3" / "dist-packages"
    assert (site / "iwdsim" / "__init__.py").is_file()
    env = {k: v for k, v in os.environ.items() if k != "IWDSIM_DATA_DIR"}
    env["PYTHONPATH"] = str(site)
    code = ("import iwdsim; print(iwdsim.data_dir); "
            "s = iwdsim.load_scenario(%r, overrides={'stop.distance_m': 5}); "
            "print(iwdsim.run(s).summary['stop_reason'])"
            % str(prefix / "share" / "iwdsim" / "scenarios" / "paper-8x8-soil.yaml"))
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True,
                       text=True, check=True)
    lines = r.stdout.split("\n")
    assert lines[0] == str(prefix / "share" / "iwdsim")
    assert lines[1] == "distance reached"
