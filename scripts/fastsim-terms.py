#!/usr/bin/env python3
"""FASTSim's backward-facing energy terms of a speed trace, beside iwdsim's balance.

Usage: scripts/fastsim-terms.py CYCLE.csv [SUMMARY.json]

Computes, from the trace alone and with the 2017 Chevrolet Bolt's FASTSim parameters (below, as
in FASTSim's vehicle database row), what FASTSim's backward-facing method (its simdrive) gives
per 1-s step: drag, rolling resistance, inertia and wheel inertia at the wheel; regeneration
share and friction braking; transmission, motor (efficiency looked up as FASTSim does, at the
1 % power grid point at or below the power) and battery losses; the auxiliary load; and the
battery energy per mile, FASTSim's labUddsKwhPerMile / labHwyKwhPerMile. With an iwdsim
summary.json of the same cycle it prints iwdsim's terms beside them (docs/validation.md,
"Cross-check against FASTSim"). Python 3, no other packages.
"""
import csv
import json
import math
import sys

# FASTSim's "2017 CHEVROLET Bolt" (its vehicle database) and physical constants (its params).
VEH_KG = 1757.8
DRAG_COEF, FRONTAL_AREA_M2 = 0.29, 2.845
AIR_DENSITY = 1.2
G = 9.81  # FASTSim's gravity
WHEEL_RR_COEF = 0.0073
WHEEL_RADIUS_M, WHEEL_INERTIA_KGM2, NUM_WHEELS = 0.336, 0.815, 4
TRANS_EFF = 0.98
MAX_MOTOR_KW = 150.0
AUX_KW = 0.25
ESS_ROUND_TRIP_EFF = 0.97
# FASTSim's regenerative-braking share of the braking power at speed v [mph]:
# max_regen / (1 + regen_a exp(-regen_b (v + 1))); FASTSim's defaults (not in the row's list).
MAX_REGEN, REGEN_A, REGEN_B = 0.98, 500.0, 0.99
MC_PWR_OUT_PERC = [0, 0.02, 0.04, 0.06, 0.08, 0.10, 0.20, 0.40, 0.60, 0.80, 1.0]
# The large-motor curve shifted by +0.01 (maximum 0.95).
MC_EFF = [0.84, 0.86, 0.88, 0.90, 0.91, 0.92, 0.94, 0.95, 0.95, 0.94, 0.93]
MPS_PER_MPH = 0.44704
M_PER_MI = 1609.344


def interp(x, xp, fp):
    if x <= xp[0]:
        return fp[0]
    if x >= xp[-1]:
        return fp[-1]
    for i in range(1, len(xp)):
        if x <= xp[i]:
            w = (x - xp[i - 1]) / (xp[i] - xp[i - 1])
            return fp[i - 1] + w * (fp[i] - fp[i - 1])
    return fp[-1]


# FASTSim's motor arrays: efficiency on 101 points of the output-power fraction.
PERC = [i / 100 for i in range(101)]
FULL_EFF = [interp(p, MC_PWR_OUT_PERC, MC_EFF) for p in PERC]
FULL_EFF[0] = 0.0
KW_OUT = [p * MAX_MOTOR_KW for p in PERC]
KW_IN = [0.0] + [KW_OUT[i] / FULL_EFF[i] for i in range(1, 101)]


def grid_eff(array, kw):
    """FASTSim's lookup: the efficiency at the last grid point below kw (index at least 1)."""
    kw = min(MAX_MOTOR_KW * 0.9999, kw)
    idx = next((i for i, a in enumerate(array) if a > kw), 0)
    return FULL_EFF[max(1, idx - 1)]


def read_cycle(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head = [h.strip() for h in rows[0]]
    t_col = head.index("cycSecs") if "cycSecs" in head else head.index("t_s")
    v_col = head.index("cycMps") if "cycMps" in head else head.index("speed_mps")
    g_col = head.index("cycGrade") if "cycGrade" in head else None
    t, v, g = [], [], []
    for r in rows[1:]:
        if not r:
            continue
        t.append(float(r[t_col]))
        v.append(float(r[v_col]))
        g.append(float(r[g_col]) if g_col is not None and r[g_col] != "" else 0.0)
    return t, v, g


def fastsim_terms(t, v, g):
    """Energies over the trace [kWh], FASTSim's backward-facing method, the trace followed."""
    e = dict.fromkeys(["drag", "rolling", "ascent", "inertia", "wheel_inertia", "traction_wheel",
                       "braking_wheel", "regen_wheel", "friction_brake", "trans_loss",
                       "motor_loss", "motor_loss_interp", "aux", "ess_loss", "ess_out"], 0.0)
    dist_m = 0.0
    for i in range(1, len(t)):
        dt = t[i] - t[i - 1]
        v0, v1 = v[i - 1], v[i]
        vavg = 0.5 * (v0 + v1)
        ang = math.atan(g[i])
        drag = 0.5 * AIR_DENSITY * DRAG_COEF * FRONTAL_AREA_M2 * vavg ** 3 / 1e3
        accel = VEH_KG / (2 * dt) * (v1 ** 2 - v0 ** 2) / 1e3
        ascent = G * math.sin(ang) * VEH_KG * vavg / 1e3
        rr = VEH_KG * G * WHEEL_RR_COEF * math.cos(ang) * vavg / 1e3
        tire = 0.5 * WHEEL_INERTIA_KGM2 * NUM_WHEELS * ((v1 / WHEEL_RADIUS_M) ** 2 -
                                                        (v0 / WHEEL_RADIUS_M) ** 2) / dt / 1e3
        wheel_kw = drag + accel + ascent + rr + tire
        h = dt / 3600.0
        for k, x in (("drag", drag), ("rolling", rr), ("ascent", ascent), ("inertia", accel),
                     ("wheel_inertia", tire)):
            e[k] += x * h
        if wheel_kw >= 0:
            trans_out = wheel_kw
            e["traction_wheel"] += wheel_kw * h
        else:
            share = MAX_REGEN / (1 + REGEN_A * math.exp(-REGEN_B * (v1 / MPS_PER_MPH + 1)))
            regen = min(MAX_MOTOR_KW * TRANS_EFF, share * -wheel_kw)
            e["braking_wheel"] += -wheel_kw * h
            e["regen_wheel"] += regen * h
            e["friction_brake"] += (-wheel_kw - regen) * h
            trans_out = -regen
        trans_in = trans_out / TRANS_EFF if trans_out > 0 else trans_out * TRANS_EFF
        e["trans_loss"] += (trans_in - trans_out) * h
        mech = trans_in
        if mech == 0:
            elec = elec_i = 0.0
        elif mech > 0:
            elec = mech / grid_eff(KW_OUT, mech)
            elec_i = mech / interp(mech / MAX_MOTOR_KW, MC_PWR_OUT_PERC, MC_EFF)
        else:
            elec = mech * grid_eff(KW_IN, -mech)
            elec_i = mech * interp(-mech / MAX_MOTOR_KW, MC_PWR_OUT_PERC, MC_EFF)
        e["motor_loss"] += (elec - mech) * h
        e["motor_loss_interp"] += (elec_i - mech) * h
        ess_out = elec + AUX_KW
        e["aux"] += AUX_KW * h
        stored = ess_out / math.sqrt(ESS_ROUND_TRIP_EFF) if ess_out > 0 else \
            ess_out * math.sqrt(ESS_ROUND_TRIP_EFF)
        e["ess_loss"] += (stored - ess_out) * h
        e["ess_out"] += stored * h
        dist_m += v1 * dt  # FASTSim's distance: the step's end speed times its length
    return e, dist_m


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    t, v, g = read_cycle(sys.argv[1])
    e, dist_m = fastsim_terms(t, v, g)
    miles = dist_m / M_PER_MI
    trap_m = sum(0.5 * (v[i] + v[i - 1]) * (t[i] - t[i - 1]) for i in range(1, len(t)))
    print(f"{sys.argv[1]}: {t[-1]:g} s, FASTSim distance {miles:.4f} mi "
          f"(trapezoid {trap_m / M_PER_MI:.4f} mi)")
    print(f"FASTSim battery energy: {e['ess_out']:.4f} kWh, {e['ess_out'] / miles:.4f} kWh/mi "
          f"(motor efficiency interpolated instead of FASTSim's grid lookup: "
          f"{(e['ess_out'] - e['motor_loss'] + e['motor_loss_interp']) / miles:.4f} kWh/mi)")
    rows = [
        ("drag", e["drag"], "balance.aero_kwh"),
        ("rolling resistance", e["rolling"], "balance.rolling_kwh"),
        ("grade", e["ascent"], "balance.grade_kwh"),
        ("inertia (net)", e["inertia"], "balance.kinetic_change_kwh"),
        ("wheel inertia (net)", e["wheel_inertia"], None),
        ("tyre slip", 0.0, "balance.slip_kwh"),
        ("turning resistance", 0.0, "balance.turning_kwh"),
        ("friction brakes", e["friction_brake"], "balance.friction_brake_kwh"),
        ("regeneration at the motor shaft", e["regen_wheel"] * TRANS_EFF, "regen_kwh"),
        ("transmission loss", e["trans_loss"], "balance.gear_loss_kwh"),
        ("motor loss", e["motor_loss"], "loss_kwh"),
        ("auxiliary", e["aux"], "battery.auxiliary_kwh"),
        ("battery loss", e["ess_loss"], "battery.loss_kwh"),
        ("battery energy drawn", e["ess_out"], "battery.drawn_kwh"),
    ]
    s = None
    if len(sys.argv) == 3:
        with open(sys.argv[2]) as f:
            s = json.load(f)

    def iwdsim(key):
        if s is None or key is None:
            return None
        node = s["battery"] if key.startswith("battery.") else s["energy"]
        for part in key.split(".")[1 if key.startswith("battery.") else 0:]:
            node = node[part]
        return node

    print("| term | FASTSim [kWh] | iwdsim [kWh] | difference [kWh/mi] |")
    print("|---|---|---|---|")
    iw_miles = s["distance_m"] / M_PER_MI if s else None
    for name, f_kwh, key in rows:
        i_kwh = iwdsim(key)
        if i_kwh is None:
            print(f"| {name} | {f_kwh:.4f} | | |")
        else:
            print(f"| {name} | {f_kwh:.4f} | {i_kwh:.4f} | "
                  f"{i_kwh / iw_miles - f_kwh / miles:+.4f} |")
    if s:
        print(f"iwdsim: {s['distance_m'] / M_PER_MI:.4f} mi, "
              f"{s['battery']['kwh_per_km'] * M_PER_MI / 1e3:.4f} kWh/mi at the battery")


if __name__ == "__main__":
    main()
