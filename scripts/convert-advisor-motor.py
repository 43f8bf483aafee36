#!/usr/bin/env python3
"""Convert the numbers of an NREL ADVISOR motor/controller data file, as kept in
motors/sources/NAME-advisor.json (written by scripts/extract-advisor-data.py), into an iwdsim
motor datasheet (motors/NAME.yaml + motors/NAME-map.csv), the format of docs/motors.md.

Python 3 standard library only. Nothing is typed by hand: every number written comes from the
data file and from the recipe below, which says, for each motor, which variable holds which
curve and which loss rule applies. How each file was read and why is in motors/NAME.source.md.

    python3 scripts/convert-advisor-motor.py            # all recipes, into motors/
    python3 scripts/convert-advisor-motor.py --check    # exit 1 if a shipped file differs

The map is written as losses [W] (map.values: loss_w), computed from the file's efficiencies by
the rules the ADVISOR file states for its own conversion (the section after mc_eff_map in each
file; the rules are restated here and in the source notes, the file's code is not used):
  * "symmetric" files (MC_AC75, MC_PM100_UQM): loss = (1/eta - 1)*T*w from the T > 0, w > 0
    quadrant only; negative torque gets the loss of the same |T| (the file's "losses are symmetric
    about zero-torque axis").
  * "signed" files (MC_PM49): T > 0: loss = (1/eta - 1)*T*w; T < 0: loss = (eta - 1)*T*w, each
    from its own cell.
In both, the 0 N*m column takes the loss of the lowest positive torque and the 0 rpm row the loss
of the lowest positive speed (the files' stated assumptions); their efficiency cells there are
placeholders and are not read.
"""

import argparse
import json
import math
import os
import sys

RPM_PER_RADPS = 60.0 / (2.0 * math.pi)


# ---------------------------------------------------------------------------------------------
# Recipes: what each shipped motor takes from its data file. A variable is named as
# (name, assignment): assignment 1 is the first assignment of the name in the ADVISOR file.
# ---------------------------------------------------------------------------------------------

RECIPES = {
    "westinghouse-ac75": {
        "name": "Westinghouse 75 kW AC induction motor/inverter (ADVISOR MC_AC75)",
        # mc_max_trq is the continuous curve: mc_description says "75-kW (continuous)" and
        # mc_overtrq_factor is "maximum overtorque capability (not continuous ...)".
        "continuous": ("mc_max_trq", 1),
        "peak": ("overtorque", ("mc_max_trq", 1), ("mc_max_gen_trq", 1), ("mc_overtrq_factor", 1)),
        "torque_axis": ("full", ("mc_map_trq", 1)),
        "loss_rule": "symmetric",
    },
    "uqm-powerphase-100": {
        "name": "UQM PowerPhase 100 PM motor/inverter (ADVISOR MC_PM100_UQM)",
        # The file's first mc_max_trq is the maximum curve, mc_max_cont_trq the continuous one;
        # its later rescaling (mc_max_trq assignment 2 = assignment 1 / mc_overtrq_factor) only
        # works around an old ADVISOR limit (its own comment) and is not used. Generating: the
        # file's estimate mc_max_gen_trq = -mc_max_trq, applied to the maximum curve.
        "continuous": ("mc_max_cont_trq", 1),
        "peak": ("given", ("mc_max_trq", 1)),
        # The file gives torques >= 0 and the efficiencies of those columns, then mirrors both to
        # negative torque; the mirror is done here.
        "torque_axis": ("mirror_nonnegative", ("mc_map_trq", 1)),
        "loss_rule": "symmetric",
    },
    "honda-pm49": {
        "name": "Honda 49 kW PM motor/controller, EV Plus (ADVISOR MC_PM49)",
        # "maximum continuous torque corresponding to speeds in mc_map_spd", overtorque 49/49 = 1
        "continuous": ("mc_max_trq", 1),
        "peak": ("overtorque", ("mc_max_trq", 1), ("mc_max_gen_trq", 1), ("mc_overtrq_factor", 1)),
        "torque_axis": ("full", ("mc_map_trq", 1)),
        "loss_rule": "signed",
    },
}


def get(data, var):
    name, assignment = var
    for v in data["variables"]:
        if v["name"] == name and v["assignment"] == assignment:
            return v["value"]
    raise SystemExit(f"{data['file']}: no assignment {assignment} of {name} in the data file")


def vector(data, var):
    v = get(data, var)
    if not isinstance(v, list) or any(isinstance(x, list) for x in v):
        raise SystemExit(f"{data['file']}: {var[0]} is not a vector")
    return v


def build(recipe, data):
    src = data["file"]
    speeds = vector(data, ("mc_map_spd", 1))
    rpm = [w * RPM_PER_RADPS for w in speeds]

    kind, tvar = recipe["torque_axis"]
    raw_t = vector(data, tvar)
    eff = get(data, ("mc_eff_map", 1))
    if kind == "full":
        torques = raw_t
    else:  # mirror: columns -T_n .. -T_1 (T_1 > 0), then T_0 = 0 .. T_n, for axis and map
        if raw_t[0] != 0.0:
            raise SystemExit(f"{src}: a mirrored torque axis must start at 0")
        torques = [-t for t in reversed(raw_t[1:])] + raw_t
        eff = [list(reversed(r[1:])) + r for r in eff]
    if len(eff) != len(speeds) or any(len(r) != len(torques) for r in eff):
        raise SystemExit(f"{src}: mc_eff_map is not {len(speeds)} speeds x {len(torques)} torques")

    loss = loss_map(eff, speeds, torques, recipe["loss_rule"], src)

    cont = [abs(x) for x in vector(data, recipe["continuous"])]
    peak = recipe["peak"]
    if peak[0] == "overtorque":
        factor = get(data, peak[3])
        mot = [factor * abs(x) for x in vector(data, peak[1])]
        gen = [factor * abs(x) for x in vector(data, peak[2])]
    else:
        mot = [abs(x) for x in vector(data, peak[1])]
        gen = list(mot)
    # No loss data above the map's torque range: the curves are cut there (stated in source.md).
    t_max, t_min = max(torques), -min(torques)
    mot = [min(x, t_max) for x in mot]
    gen = [min(x, t_min) for x in gen]
    for c in (cont, mot, gen):
        if len(c) != len(speeds):
            raise SystemExit(f"{src}: a torque curve does not have one value per mc_map_spd")

    voltage = data["stated_dc_voltage"]["volts"] if data["stated_dc_voltage"] else None
    return {
        "rpm": rpm,
        "torques": torques,
        "loss": loss,
        "cont": cont,
        "mot": mot,
        "gen": gen,
        "inertia": get(data, ("mc_inertia", 1)),  # 0 in the file = unknown
        "mass": get(data, ("mc_mass", 1)),
        "voltage": voltage,
        "file": src,
    }


def loss_map(eff, speeds, torques, rule, src):
    n_w, n_t = len(speeds), len(torques)
    if speeds[0] != 0.0 or any(w <= 0 for w in speeds[1:]):
        raise SystemExit(f"{src}: speed axis must start at 0 and be positive after it")
    z = [j for j, t in enumerate(torques) if t == 0.0]
    if len(z) != 1:
        raise SystemExit(f"{src}: torque axis must hold 0 exactly once")
    z = z[0]
    loss = [[0.0] * n_t for _ in range(n_w)]
    for i in range(1, n_w):
        w = speeds[i]
        for j, t in enumerate(torques):
            if t > 0:
                loss[i][j] = (1.0 / eff[i][j] - 1.0) * t * w
            elif t < 0 and rule == "signed":
                loss[i][j] = (eff[i][j] - 1.0) * t * w
        if rule == "symmetric":
            pos = {torques[j]: loss[i][j] for j in range(n_t) if torques[j] > 0}
            for j, t in enumerate(torques):
                if t < 0:
                    if -t not in pos:
                        raise SystemExit(f"{src}: torque {t} has no positive mirror")
                    loss[i][j] = pos[-t]
        loss[i][z] = loss[i][z + 1]  # zero torque: the lowest positive torque's loss
    loss[0] = list(loss[1])  # zero speed: the lowest positive speed's loss
    return loss


# ---------------------------------------------------------------------------------------------
# Writing
# ---------------------------------------------------------------------------------------------


def num(x):
    s = f"{x:.6g}"
    return s if "e" not in s else f"{x:.6f}".rstrip("0").rstrip(".")


def flow(values):
    return "[" + ", ".join(num(v) for v in values) + "]"


def yaml_text(key, recipe, d):
    lines = [
        f"# Generated by scripts/convert-advisor-motor.py from motors/sources/{key}-advisor.json;"
        " do not edit by hand.",
        f"# Every number's origin: motors/{key}.source.md",
        "format: iwdsim-motor-1",
        f'name: "{recipe["name"]}"',
        f'source: "NREL ADVISOR data file {d["file"]}; see {key}.source.md"',
    ]
    if d["voltage"] is not None:
        lines.append(f"data_voltage_v: {num(d['voltage'])}")
    lines.append(f"max_speed_rpm: {num(d['rpm'][-1])}")
    if d["inertia"] > 0:
        lines.append(f"rotor_inertia_kgm2: {num(d['inertia'])}")
    lines += [
        f"mass_kg: {num(d['mass'])}",
        "mass_includes_inverter: true",
        "peak_torque:",
        f"  speed_rpm: {flow(d['rpm'])}",
        f"  motoring_nm: {flow(d['mot'])}",
        f"  generating_nm: {flow(d['gen'])}",
        "continuous_torque:",
        f"  speed_rpm: {flow(d['rpm'])}",
        f"  torque_nm: {flow(d['cont'])}",
        "map:",
        "  values: loss_w",
        "  includes_inverter: true",
        f"  file: {key}-map.csv",
    ]
    return "\n".join(lines) + "\n"


def csv_text(key, recipe, d):
    out = [
        f"# Generated by scripts/convert-advisor-motor.py from motors/sources/{key}-advisor.json;"
        " do not edit by hand.",
        "# Loss [W] of motor + controller; rows: speed [rpm], columns: torque [N*m].",
        "speed_rpm\\torque_nm," + ",".join(num(t) for t in d["torques"]),
    ]
    for r, row in zip(d["rpm"], d["loss"]):
        out.append(num(r) + "," + ",".join(num(x) for x in row))
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--motors", default=os.path.join(os.path.dirname(__file__), "..", "motors"))
    ap.add_argument("--check", action="store_true", help="compare with the shipped files")
    args = ap.parse_args()
    differ = False
    for key, recipe in RECIPES.items():
        path = os.path.join(args.motors, "sources", f"{key}-advisor.json")
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
        d = build(recipe, data)
        for name, body in ((f"{key}.yaml", yaml_text(key, recipe, d)),
                           (f"{key}-map.csv", csv_text(key, recipe, d))):
            target = os.path.join(args.motors, name)
            if args.check:
                try:
                    with open(target, encoding="utf-8") as f:
                        same = f.read() == body
                except FileNotFoundError:
                    same = False
                if not same:
                    print(f"differs: {target}", file=sys.stderr)
                    differ = True
            else:
                tmp = target + ".tmp"
                with open(tmp, "w", encoding="utf-8", newline="\n") as f:
                    f.write(body)
                os.replace(tmp, target)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
