#!/usr/bin/python3
"""Curvature spectrum of a GPS route, raw and smoothed (docs/routes.md §8.3).

Writes one scenario per smoothing window around a shipped real track, has `iwdsim route
--scenario` compute each route CSV (curvature every 0.5 m), and plots the power spectral density
of k(s) (Welch: Hann segments of 1024 samples = 512 m, half overlapping) of each:

    /usr/bin/python3 scripts/gps-curvature-psd.py [--iwdsim build/release/src/iwdsim]
        [--track roads/gps/strava-morning-ride.gpx] [-o docs/gps-figures/curvature-psd.png]

The CSVs it plots are iwdsim's own output, computed anew in a temporary folder (`--keep DIR`
keeps them there instead).
"""
import argparse
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.signal import welch  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Plan-view windows [m]: 2 m is the least a degree-3 fit takes at 0.5 m (5 samples: the polyline
# as measured), 40 m the default, 150 m the window the noisy-circle test needs.
WINDOWS = [2, 40, 150]


def route_csv(iwdsim, track, window, out_dir):
    scenario = os.path.join(out_dir, f"w{window}.yaml")
    with open(scenario, "w") as f:
        f.write(f"vehicle: {ROOT}/vehicles/paper-8x8.yaml\n"
                f"route: {{ gps: {{ file: {track}, surface: secondary-paved, "
                f"smoothing: {{ window_m: {window} }} }} }}\n"
                "driver: { type: auto, qualification: average }\n")
    csv = os.path.join(out_dir, f"curvature-psd-{window}.csv")
    subprocess.run([iwdsim, "route", "--scenario", scenario, "--spacing-m", "0.5", "-o", csv],
                   check=True, stdout=subprocess.DEVNULL)
    return csv


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--iwdsim", default=os.path.join(ROOT, "build/release/src/iwdsim"))
    ap.add_argument("--track", default=os.path.join(ROOT, "roads/gps/strava-morning-ride.gpx"))
    ap.add_argument("-o", "--output", default=os.path.join(ROOT, "docs/gps-figures/curvature-psd.png"))
    ap.add_argument("--keep", help="folder to keep the route CSVs in")
    a = ap.parse_args()
    fig, ax = plt.subplots(figsize=(7.5, 4.5), dpi=120)
    with tempfile.TemporaryDirectory() as tmp:
        for w in WINDOWS:
            csv = route_csv(a.iwdsim, os.path.abspath(a.track), w, tmp)
            data = np.genfromtxt(csv, delimiter=",", names=True)
            k = data["curvature_per_m"]
            # Rows every 0.5 m but the last: drop it so that the spacing is uniform.
            freq, psd = welch(k[:-1], fs=2.0, window="hann", nperseg=1024, noverlap=512,
                              detrend="constant")
            label = "as measured (2 m)" if w == WINDOWS[0] else f"window {w} m"
            ax.loglog(freq[1:], psd[1:], label=f"{label}: std(k) {np.std(k):.3g} 1/m")
            if a.keep:
                os.makedirs(a.keep, exist_ok=True)
                os.replace(csv, os.path.join(a.keep, os.path.basename(csv)))
    ax.set_xlabel("spatial frequency [cycles/m]")
    ax.set_ylabel("PSD of curvature [(1/m)² per cycle/m]")
    ax.set_title(f"Curvature spectrum of {os.path.basename(a.track)}, Savitzky–Golay degree 3")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.output)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
