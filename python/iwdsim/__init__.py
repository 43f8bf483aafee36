"""iwdsim from Python: scenarios, runs, sessions and campaigns of the C++ library (docs/python.md).

Every function here calls the library the command line calls; the files a run or a campaign
writes are those of `iwdsim run` and `iwdsim campaign`, byte for byte.
"""

import os as _os
from pathlib import Path as _Path


def _find_data_dir():
    """The folder that holds roads/ (the road presets): $IWDSIM_DATA_DIR if set, else the first
    folder above this package holding roads/ (a build tree inside the source tree) or
    share/iwdsim/roads (an install prefix, cmake --install)."""
    given = _os.environ.get("IWDSIM_DATA_DIR")
    if given:
        return given
    for d in _Path(__file__).resolve().parents:
        if (d / "roads").is_dir():
            return str(d)
        if (d / "share" / "iwdsim" / "roads").is_dir():
            return str(d / "share" / "iwdsim")
    return None


# The library reads IWDSIM_DATA_DIR (src/io/road_file.cpp): set it for this process only when the
# user has not, so that presets are found wherever the package is.
_data = _find_data_dir()
if _data and not _os.environ.get("IWDSIM_DATA_DIR"):
    _os.environ["IWDSIM_DATA_DIR"] = _data
data_dir = _data

from ._iwdsim import (  # noqa: E402
    InputError,
    NumericalError,
    Observation,
    Scenario,
    Snapshot,
    build_id,
    version,
)
import collections.abc as _abc  # noqa: E402

_abc.Mapping.register(Observation)  # a read-only mapping, as a driver reads it

from ._api import (  # noqa: E402
    CampaignResult,
    Result,
    Session,
    campaign,
    load_scenario,
    run,
)

__all__ = [
    "CampaignResult",
    "InputError",
    "NumericalError",
    "Observation",
    "Result",
    "Scenario",
    "Session",
    "Snapshot",
    "build_id",
    "campaign",
    "data_dir",
    "load_scenario",
    "run",
    "version",
]
