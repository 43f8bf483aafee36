#!/usr/bin/env python3
"""Extract the numbers of an NREL ADVISOR motor/controller data file (MC_*.m) into a data file
motors/sources/NAME-advisor.json: the values of the assignments the conversion uses, evaluated
(units as the file writes them, stated per variable), the file's header text, and where the file
was found. No code of the file is kept: only numbers and its comment text.

Python 3 standard library only. The .m files are not in this repository; fetch one from the
repository, path and commit named in the data file's `found_at`, then:

    python3 scripts/extract-advisor-data.py DIR            # DIR holds the MC_*.m files: write
    python3 scripts/extract-advisor-data.py --check DIR    # exit 1 if a shipped data file differs

scripts/convert-advisor-motor.py then turns the data files into the datasheets.
"""

import argparse
import json
import math
import os
import re
import sys

# ---------------------------------------------------------------------------------------------
# A small evaluator for the MATLAB subset of ADVISOR data files: numbers, pi, [matrices] (rows
# by newline or ';', elements by blanks or ','), + - * / ^ .* ./ with scalar broadcasting,
# transpose ', parentheses, mean() of a vector, and names assigned earlier in the file.
# Statements it cannot read are skipped (listed with --verbose); a variable the spec needs that
# was not read fails loudly.
# ---------------------------------------------------------------------------------------------


class Unsupported(Exception):
    pass


def strip_comments(text):
    out = []
    for line in text.split("\n"):
        in_str = False
        cut = len(line)
        for i, ch in enumerate(line):
            if ch == "'":
                # a quote opens a string only where a value cannot end (after '=', '(', ',', '[', blank)
                prev = line[:i].rstrip()[-1:] if line[:i].strip() else ""
                if in_str:
                    in_str = False
                elif prev in ("=", "(", ",", "[", ""):
                    in_str = True
            elif ch == "%" and not in_str:
                cut = i
                break
        out.append(line[:cut])
    text = "\n".join(out)
    return re.sub(r"\.\.\.[^\n]*\n", " ", text)  # continuation: the rest of the line is ignored


def split_statements(text):
    stmts, depth, cur = [], 0, []
    for ch in text:
        if ch in "[(":
            depth += 1
        elif ch in "])":
            depth -= 1
        if depth == 0 and ch in ";\n":
            stmts.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    stmts.append("".join(cur))
    return [s.strip() for s in stmts if s.strip()]


NUMBER = re.compile(r"[-+]?(\d+\.\d*|\.\d+|\d+)([eE][-+]?\d+)?")


def parse_matrix(body):
    rows = []
    for row in re.split(r"[;\n]", body):
        toks = [t for t in re.split(r"[\s,]+", row) if t]
        if not toks:
            continue
        vals = []
        for t in toks:
            if not NUMBER.fullmatch(t):
                raise Unsupported("matrix element " + t)
            vals.append(float(t))
        rows.append(vals)
    if len({len(r) for r in rows}) > 1:
        raise Unsupported("ragged matrix")
    return rows


def is_scalar(v):
    return isinstance(v, float)


def elementwise(a, b, op):
    if is_scalar(a) and is_scalar(b):
        return op(a, b)
    if is_scalar(a):
        return [[op(a, x) for x in r] for r in b]
    if is_scalar(b):
        return [[op(x, b) for x in r] for r in a]
    if len(a) != len(b) or len(a[0]) != len(b[0]):
        raise Unsupported("shape mismatch")
    return [[op(x, y) for x, y in zip(ra, rb)] for ra, rb in zip(a, b)]


class Evaluator:
    def __init__(self, text, env):
        self.s, self.i, self.env = text, 0, env

    def peek(self):
        while self.i < len(self.s) and self.s[self.i] in " \t\n":
            self.i += 1
        return self.s[self.i] if self.i < len(self.s) else ""

    def run(self):
        v = self.expr()
        if self.peek():
            raise Unsupported("trailing " + self.s[self.i:])
        return v

    def expr(self):
        v = self.term()
        while self.peek() in ("+", "-") and self.peek():
            op = self.s[self.i]
            self.i += 1
            w = self.term()
            v = elementwise(v, w, (lambda x, y: x + y) if op == "+" else (lambda x, y: x - y))
        return v

    def term(self):
        v = self.power()
        while self.peek() in ("*", "/", "."):
            dotted = self.s[self.i] == "."
            if dotted and self.s[self.i + 1 : self.i + 2] not in ("*", "/"):
                raise Unsupported("cannot read at " + self.s[self.i : self.i + 20])
            self.i += 2 if dotted else 1
            op = self.s[self.i - 1]
            w = self.power()
            if not dotted and not (is_scalar(v) or is_scalar(w)):
                raise Unsupported("matrix product")
            v = elementwise(v, w, (lambda x, y: x * y) if op == "*" else (lambda x, y: x / y))
        return v

    def power(self):
        v = self.unary()
        if self.peek() == "^":
            self.i += 1
            w = self.unary()
            if not (is_scalar(v) and is_scalar(w)):
                raise Unsupported("matrix power")
            v = v**w
        return v

    def unary(self):
        c = self.peek()
        if c in ("-", "+"):
            self.i += 1
            v = self.unary()
            return elementwise(v, -1.0 if c == "-" else 1.0, lambda x, y: x * y)
        return self.postfix()

    def postfix(self):
        v = self.primary()
        while self.i < len(self.s) and self.s[self.i] == "'":
            self.i += 1
            v = v if is_scalar(v) else [list(col) for col in zip(*v)]
        return v

    def primary(self):
        c = self.peek()
        if c == "(":
            self.i += 1
            v = self.expr()
            if self.peek() != ")":
                raise Unsupported("missing )")
            self.i += 1
            return v
        if c == "[":
            depth, j = 0, self.i
            while j < len(self.s):
                depth += {"[": 1, "]": -1}.get(self.s[j], 0)
                if depth == 0:
                    break
                j += 1
            body, self.i = self.s[self.i + 1 : j], j + 1
            return parse_matrix(body)
        m = NUMBER.match(self.s, self.i)
        if m and c not in ("+", "-"):
            self.i = m.end()
            return float(m.group(0))
        m = re.compile(r"[A-Za-z_]\w*").match(self.s, self.i)
        if m:
            name = m.group(0)
            self.i = m.end()
            if self.peek() == "(" and name == "mean":  # of a vector
                self.i += 1
                arg = self.expr()
                if self.peek() != ")":
                    raise Unsupported("missing )")
                self.i += 1
                if is_scalar(arg) or (len(arg) > 1 and len(arg[0]) > 1):
                    raise Unsupported("mean of a matrix")
                vals = [x for r in arg for x in r]
                return sum(vals) / len(vals)
            if self.peek() == "(":
                raise Unsupported("function call " + name)
            if name == "pi":
                return math.pi
            if name in self.env:
                return self.env[name]
            raise Unsupported("unknown name " + name)
        raise Unsupported("cannot read at " + self.s[self.i : self.i + 20])


def read_assignments(text):
    """Every `name = expr` the evaluator can read, in file order: {name: [value, ...]}."""
    env, found, skipped = {}, {}, []
    for st in split_statements(strip_comments(text)):
        m = re.fullmatch(r"([A-Za-z_]\w*)\s*=\s*(.+)", st, re.S)
        if not m or m.group(2).lstrip().startswith("="):
            continue
        name, rhs = m.group(1), m.group(2)
        try:
            val = Evaluator(rhs, env).run()
        except (Unsupported, ZeroDivisionError, OverflowError):
            skipped.append(st[:60])
            continue
        env[name] = val
        found.setdefault(name, []).append(val)
    return found, skipped


def vector(v, what):
    if is_scalar(v):
        return [v]
    if len(v) == 1:
        return list(v[0])
    if all(len(r) == 1 for r in v):
        return [r[0] for r in v]
    raise SystemExit(f"{what}: expected a vector, found a {len(v)}x{len(v[0])} matrix")




# ---------------------------------------------------------------------------------------------
# What is kept of each file: its place, and the variables the conversion or the notes use, with
# the unit the file states for each. "assignment" 1 is the first assignment of the name in the
# file, 2 the second (MC_PM100_UQM rescales its curve after giving it).
# ---------------------------------------------------------------------------------------------

FOUND_AT = {"repository": "sateesh12/impact-of-uc-on-li-ion",
            "commit": "e2748479579838b92d7c4543dbd9669ee65e78d0"}
ALSO_AT = "Odiway/temsasim, same path"

COMMON = [
    ("mc_max_crrnt", 1, "A"),
    ("mc_min_volts", 1, "V"),
    ("mc_inertia", 1, "kg*m^2"),
    ("mc_mass", 1, "kg"),
    ("mc_cp", 1, "J/(kg*K)"),
    ("mc_tstat", 1, "degC"),
    ("mc_sarea", 1, "m^2"),
]

SPECS = {
    "westinghouse-ac75": {
        "file": "MC_AC75.m",
        "variables": [
            ("mc_map_spd", 1, "rad/s (written as rpm * (2*pi/60))"),
            ("mc_map_trq", 1, "N*m (written as ft*lbf * 4.448/3.281)"),
            ("mc_eff_map", 1, "fraction; rows: mc_map_spd, columns: mc_map_trq"),
            ("mc_max_trq", 1, "N*m (written as ft*lbf * 4.448/3.281); one per mc_map_spd"),
            ("mc_max_gen_trq", 1, "N*m (written as -1 * ft*lbf * 4.448/3.281); one per mc_map_spd"),
            ("mc_overtrq_factor", 1, "--"),
        ] + COMMON,
    },
    "uqm-powerphase-100": {
        "file": "MC_PM100_UQM.m",
        "variables": [
            ("mc_map_spd", 1, "rad/s (written as rpm * (2*pi/60))"),
            ("mc_map_trq", 1, "N*m, torques >= 0 only (the file mirrors them to negative torque "
                              "in its next assignment)"),
            ("mc_eff_map", 1, "fraction (written in per cent, torque rows x speed columns, then "
                              "transposed and divided by 100 by the file); rows: mc_map_spd, "
                              "columns: the torques of mc_map_trq assignment 1"),
            ("mc_max_trq", 1, "N*m; one per mc_map_spd"),
            ("mc_max_cont_trq", 1, "N*m; one per mc_map_spd"),
            ("mc_overtrq_factor", 1, "-- (mean of mc_max_trq ./ mc_max_cont_trq)"),
            ("mc_max_trq", 2, "N*m (mc_max_trq assignment 1 / mc_overtrq_factor)"),
            ("mc_max_gen_trq", 1, "N*m (-mc_max_trq, assignment 2); one per mc_map_spd"),
        ] + COMMON,
    },
    "honda-pm49": {
        "file": "MC_PM49.m",
        "variables": [
            ("mc_map_spd", 1, "rad/s (written as rpm * (2*pi)/60)"),
            ("mc_map_trq", 1, "N*m"),
            ("mc_eff_map", 1, "fraction (written as 0.01 * per cent); rows: mc_map_spd, columns: "
                              "mc_map_trq"),
            ("mc_max_trq", 1, "N*m; one per mc_map_spd"),
            ("mc_max_gen_trq", 1, "N*m (written as -1 * [...]); one per mc_map_spd"),
            ("mc_overtrq_factor", 1, "-- (written as 49/49)"),
        ] + COMMON,
    },
}

HEADER_LABELS = ("Data source", "Data confidence level", "Notes", "Created on", "By")


def header_text(raw):
    """The comment lines at the head of the file, before its first statement, without the '%'."""
    lines = []
    for line in raw.split("\n"):
        if not line.strip().startswith("%"):
            break
        lines.append(line.strip().lstrip("%").strip())
    return lines


def header_fields(lines):
    """{label: text} for the labelled paragraphs of the head (label lines 'Label: text')."""
    fields, cur = {}, None
    title = next((ln for ln in lines if ln), "")
    for ln in lines[1:]:
        label = next((lb for lb in HEADER_LABELS if ln.startswith(lb + ":")), None)
        if label:
            cur = label
            fields[cur] = ln[len(label) + 1 :].strip()
        elif not ln or ln.startswith("Revision history") or set(ln) <= {"%"}:
            cur = None
        elif cur:
            fields[cur] = (fields[cur] + "\n" + ln).strip()
    out = {"title": title}
    for lb in HEADER_LABELS:
        out[lb.lower().replace(" ", "_")] = fields.get(lb)
    return out


def string_value(raw, name):
    m = re.search(r"^\s*" + name + r"\s*=\s*'([^']*)'", raw, re.M)
    return m.group(1) if m else None


def assignment_comment(raw, name, index):
    """The comment text next to the index-th (1-based) assignment of name: the comment-only
    lines just above it, the comments on the statement's own lines, and the comment-only lines
    just below it that do not head the next statement."""
    lines = raw.split("\n")
    starts = [i for i, ln in enumerate(lines) if re.match(r"\s*" + name + r"\s*=[^=]", ln)]
    if len(starts) < index:
        return None
    i = starts[index - 1]
    above = []
    j = i - 1
    while j >= 0 and lines[j].strip().startswith("%") and not set(lines[j].strip()) <= {"%"}:
        above.insert(0, lines[j].strip().lstrip("%").strip())
        j -= 1
    own, depth, k = [], 0, i
    while k < len(lines):
        code, _, comment = lines[k].partition("%")
        if comment.strip():
            own.append(comment.strip())
        depth += code.count("[") - code.count("]")
        if depth <= 0 and "..." not in code:
            break
        k += 1
    # comment-only lines right after the statement, unless they head the next statement
    below, k = [], k + 1
    while k < len(lines) and lines[k].strip().startswith("%") and not set(lines[k].strip()) <= {"%"}:
        below.append(lines[k].strip().lstrip("%").strip())
        k += 1
    if k < len(lines) and lines[k].strip():
        below = []
    text = " ".join(above + own + below).strip()
    return text or None


def stated_voltage(fields):
    for key in ("notes", "data_source"):
        m = re.search(r"([^.\n]*\b(\d+(?:\.\d+)?) ?V system[^.\n]*\.)", fields.get(key) or "")
        if m:
            return {"volts": float(m.group(2)), "sentence": m.group(1).strip()}
    return None


def extract(spec, raw):
    found, skipped = read_assignments(raw)
    fields = header_fields(header_text(raw))
    variables = []
    for name, index, unit in spec["variables"]:
        if name not in found or len(found[name]) < index:
            raise SystemExit(f"{spec['file']}: assignment {index} of {name} not found or not read")
        value = found[name][index - 1]
        if not is_scalar(value) and len(value) == 1:
            value = value[0]  # a row vector as a plain list
        variables.append({
            "name": name,
            "assignment": index,
            "unit": unit,
            "file_comment": assignment_comment(raw, name, index),
            "value": value,
        })
    return {
        "what": "Numbers and header text of an NREL ADVISOR motor/controller data file, written by "
                "scripts/extract-advisor-data.py (data only; the file's code is not kept). "
                "Licence of the ADVISOR tree: ADVISOR-license.txt.",
        "file": spec["file"],
        "found_at": dict(FOUND_AT, path="advisor/data/motor/" + spec["file"]),
        "also_at": ALSO_AT,
        "header": fields,
        "mc_description": string_value(raw, "mc_description"),
        "stated_dc_voltage": stated_voltage(fields),
        "variables": variables,
    }


def dump(obj):
    """JSON with every number as Python's shortest round-trip text; a matrix one row a line."""
    def enc(v, indent):
        pad = "  " * indent
        if isinstance(v, dict):
            items = [f'{pad}  {json.dumps(k)}: {enc(x, indent + 1)}' for k, x in v.items()]
            return "{\n" + ",\n".join(items) + "\n" + pad + "}"
        if isinstance(v, list) and v and isinstance(v[0], list):
            rows = [pad + "  " + json.dumps(r) for r in v]
            return "[\n" + ",\n".join(rows) + "\n" + pad + "]"
        if isinstance(v, list) and v and isinstance(v[0], dict):
            return "[\n" + ",\n".join(pad + "  " + enc(x, indent + 1) for x in v) + "\n" + pad + "]"
        return json.dumps(v, ensure_ascii=False)
    return enc(obj, 0) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", help="folder holding the MC_*.m files")
    ap.add_argument("--motors", default=os.path.join(os.path.dirname(__file__), "..", "motors"))
    ap.add_argument("--check", action="store_true", help="compare with the shipped data files")
    ap.add_argument("--verbose", action="store_true", help="list the statements not read")
    args = ap.parse_args()
    differ = False
    for key, spec in SPECS.items():
        with open(os.path.join(args.dir, spec["file"]), encoding="utf-8", newline="") as f:
            raw = f.read().replace("\r\n", "\n")
        if args.verbose:
            for s in read_assignments(raw)[1]:
                print(f"{spec['file']}: not read: {s}", file=sys.stderr)
        body = dump(extract(spec, raw))
        target = os.path.join(args.motors, "sources", f"{key}-advisor.json")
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
