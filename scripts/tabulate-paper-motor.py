#!/usr/bin/env python3
"""Tabulates the paper's motor (docs/model.md §2.1 and §2.3) as a motor datasheet.

Usage: scripts/tabulate-paper-motor.py [OUT_DIR]   (default: motors/)

Writes OUT_DIR/paper-62kw.yaml (the eq. (2) envelope, 62.5 kW / 1000 N·m / 4000 rpm, rotor
inertia 0.08 kg·m²), OUT_DIR/paper-62kw-map.csv (the five-term loss formula of docs/model.md
§2.3 as a loss map over speed × signed torque) and OUT_DIR/paper-62kw-copper.csv (its copper
term k_c T² on the same grid). motors/paper-62kw.source.md says why the grid is what it is.
Python 3, no other packages; the output is the same on every run.
"""
import math
import os
import sys

# The paper's motor (docs/model.md §2.1, §2.3, §9: vehicles/paper-8x8.yaml).
M_MAX_NM, N_MAX_W, RPM_MAX = 1000.0, 62500.0, 4000.0
K_C, K_I, K_W, P0_W, K_P = 0.012, 0.15, 4.0e-6, 300.0, 0.02
RPM_PER_RADPS = 30.0 / math.pi


def loss_w(t_nm, w_radps):
    """docs/model.md §2.3: k_c T² + k_i |ω|^1.5 + k_w |ω|³ + a P_0 + k_p |T ω|."""
    t, w = abs(t_nm), abs(w_radps)
    a = min(1.0, w + t)
    return K_C * t * t + K_I * w ** 1.5 + K_W * w ** 3 + a * P0_W + K_P * t * w


def num(x):
    """Shortest text that reads back as the same double."""
    return repr(float(x)) if x != int(x) else str(int(x))


def peak_curve():
    """Eq. (2): M_max to the corner speed N_max/M_max, N_max/ω above, to 4000 rpm."""
    corner_rpm = N_MAX_W / M_MAX_NM * RPM_PER_RADPS
    speeds = [0.0, corner_rpm] + [float(r) for r in range(625, 4001, 25)]
    torques = [M_MAX_NM if r <= corner_rpm else N_MAX_W / (r / RPM_PER_RADPS) for r in speeds]
    return speeds, torques


def grid():
    # Speeds: 0, 1 rad/s (where the fixed loss P_0 has come in), then every 100 rpm. Torques:
    # every 25 N·m, with ±1 N·m (P_0's other ramp). The |T ω| term is bilinear in each cell and
    # exact; the others are smooth: docs/motors.md ("The paper's motor") gives the error.
    speeds = [0.0, RPM_PER_RADPS] + [float(r) for r in range(100, 4001, 100)]
    torques = sorted({float(t) for t in range(-1000, 1001, 25)} | {-1.0, 1.0})
    return speeds, torques


def write_csv(path, speeds, torques, cell, what):
    with open(path, "w", encoding="utf-8") as f:
        f.write(f"# {what}, written by scripts/tabulate-paper-motor.py\n")
        f.write("speed_rpm\\torque_nm," + ",".join(num(t) for t in torques) + "\n")
        for r in speeds:
            w = r / RPM_PER_RADPS
            f.write(num(r) + "," + ",".join(num(round(cell(t, w), 6)) for t in torques) + "\n")


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "motors"
    os.makedirs(out, exist_ok=True)
    speeds, torques = grid()
    write_csv(os.path.join(out, "paper-62kw-map.csv"), speeds, torques, loss_w,
              "Loss [W] of the paper's motor (docs/model.md §2.3), motor + inverter")
    write_csv(os.path.join(out, "paper-62kw-copper.csv"), speeds, torques,
              lambda t, w: K_C * t * t, "Copper loss k_c T² [W] of the paper's motor")
    ps, pt = peak_curve()
    seq = lambda xs: "[" + ", ".join(num(round(x, 9)) for x in xs) + "]"
    with open(os.path.join(out, "paper-62kw.yaml"), "w", encoding="utf-8") as f:
        f.write(f"""# The paper's motor (Kotiev et al., Table 1; docs/model.md §2.1, §2.3) as a datasheet.
# Written by scripts/tabulate-paper-motor.py; how and why: paper-62kw.source.md.
format: iwdsim-motor-1
name: "Paper 8x8 motor, 62.5 kW / 1000 N·m / 4000 rpm (tabulated)"
source: "Kotiev et al. Table 1 and docs/model.md §2.1/§2.3, tabulated; see paper-62kw.source.md"
data_voltage_v: 650          # not in the paper; used only with an internal-resistance battery
max_speed_rpm: {num(RPM_MAX)}
rotor_inertia_kgm2: 0.08     # docs/model.md §9 estimate
peak_torque:                 # eq. (2): 1000 N·m to {N_MAX_W / M_MAX_NM * RPM_PER_RADPS:.3f} rpm, then 62.5 kW / ω
  speed_rpm: {seq(ps)}
  motoring_nm: {seq(pt)}
  generating_nm: {seq(pt)}
map:
  values: loss_w
  includes_inverter: true    # the formula's P_0 and k_p |T ω| are the drive's
  file: paper-62kw-map.csv
copper:
  reference_c: 20            # the paper gives k_c without a temperature
  loss_file: paper-62kw-copper.csv
""")


if __name__ == "__main__":
    main()
