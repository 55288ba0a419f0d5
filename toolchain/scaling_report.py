#!/usr/bin/python3
"""The table, the fits and the plot of toolchain/scaling.sh (docs/results/scaling.md).

  scaling_report.py gen-line ROBOT BEST_MS SUMMARY.txt REPORT.json
      one line of WORK/gen.tsv from tauguard-gen's summary and its fixed-point report
  scaling_report.py report WORK
      reads WORK/gen.tsv, host.tsv, mcu.tsv; prints the table (Markdown), the fitted exponents
      and a text rendering of the plot; writes WORK/scaling.dat, scaling.gp and scaling.png

Missing figures are printed as what happened ("image failed", "not measured"), never guessed.
Exit status 0, or 2 with a message naming the file that does not parse.
"""
import json
import math
import os
import re
import subprocess
import sys


def die(msg):
    print("scaling_report.py: " + msg, file=sys.stderr)
    sys.exit(2)


def ops_of(summary, name):
    m = re.search(r"^\s+" + re.escape(name) + r"\s+(\d+) ops", summary, re.M)
    if not m:
        die("no operation count of %s in the generator's summary" % name)
    return int(m.group(1))


def gen_line(robot, best_ms, summary_path, report_path):
    summary = open(summary_path).read()
    m = re.search(r"^robot \S+ \(.*\): (\d+) revolute joints", summary, re.M)
    if not m:
        die(summary_path + ": no 'robot ... N revolute joints' line")
    n = int(m.group(1))
    base = re.search(r"^base parameters: (\d+)", summary, re.M)
    deriv = re.search(r"^derivation: ([0-9.eE+-]+) s", summary, re.M)
    if not base or not deriv:
        die(summary_path + ": no 'base parameters:' or 'derivation:' line")
    try:
        report = json.load(open(report_path))
    except (OSError, ValueError) as e:
        die("%s: %s" % (report_path, e))
    bounds = {f["name"]: f["worst_bound"] for f in report["functions"]}
    for f in ("observer_terms_fx", "observer_and_model_terms_fx"):
        if f not in bounds:
            die("%s: no function %s" % (report_path, f))
    fields = [robot, n, best_ms, deriv.group(1), base.group(1),
              ops_of(summary, "observer_terms"), ops_of(summary, "observer_and_model_terms"),
              ops_of(summary, "observer_terms_fx"), ops_of(summary, "observer_and_model_terms_fx"),
              "%.3g" % bounds["observer_terms_fx"], "%.3g" % bounds["observer_and_model_terms_fx"]]
    print("\t".join(str(x) for x in fields))


def detector_file(work, robot):
    return os.path.join(work, "arms", robot + "_detector.yaml") if robot.startswith("random") else \
        os.path.join("robots", robot + "_detector.yaml")


def largest_torque_limit(work, robot):
    """The largest joint torque limit of the robot's description (YAML 'torque:' or URDF 'effort=')."""
    det = detector_file(work, robot)
    m = re.search(r"^description:\s*(\S+)", open(det).read(), re.M)
    if not m:
        die(det + ": no description: line")
    text = open(os.path.join(os.path.dirname(det), m.group(1))).read()
    values = re.findall(r"\btorque:\s*([0-9.eE+]+)", text) + re.findall(r'effort="([0-9.eE+]+)"', text)
    if not values:
        die("%s: no torque limit found" % m.group(1))
    return max(float(v) for v in values)


def widest_range(work, robot, function):
    """The widest proven |range| over the outputs of a fixed-point function (its report)."""
    path = os.path.join(work, "gen", robot, robot + "_model_fx_report.json")
    f = [f for f in json.load(open(path))["functions"] if f["name"] == function]
    if not f:
        die("%s: no function %s" % (path, function))
    return max(max(abs(o["range"][0]), abs(o["range"][1])) for o in f[0]["outputs"])


def read_rows(work):
    rows = {}
    order = []
    for line in open(os.path.join(work, "gen.tsv")):
        f = line.rstrip("\n").split("\t")
        if len(f) != 11:
            die("gen.tsv: bad line: " + line)
        r = {"robot": f[0], "n": int(f[1]), "gen_ms": float(f[2]), "deriv_s": float(f[3]), "base": int(f[4]),
             "ot_d": int(f[5]), "omt_d": int(f[6]), "ot_fx": int(f[7]), "omt_fx": int(f[8]),
             "ot_bound": float(f[9]), "omt_bound": float(f[10]), "host": None, "mcu": "not measured",
             "ot_range": widest_range(work, f[0], "observer_terms_fx"), "torque": largest_torque_limit(work, f[0])}
        rows[f[0]] = r
        order.append(f[0])
    host_path = os.path.join(work, "host.tsv")
    if os.path.exists(host_path):
        for line in open(host_path):
            f = line.split()
            d = dict(zip(f[0::2], f[1::2]))
            keys = ("robot", "fixed_ns", "double_ns", "fixed_faults", "double_faults", "build_s")
            if any(k not in d for k in keys) or d["robot"] not in rows:
                die("host.tsv: bad line: " + line)
            # the fixed and double detectors' latched fault bits, 0 when clean
            double = None if d["double_ns"] == "none" else float(d["double_ns"])
            rows[d["robot"]]["host"] = {"fixed": float(d["fixed_ns"]), "double": double,
                                       "faults": (d["fixed_faults"], d["double_faults"]), "build_s": int(d["build_s"])}
    mcu_path = os.path.join(work, "mcu.tsv")
    if os.path.exists(mcu_path):
        for line in open(mcu_path):
            f = line.split()
            if not f or f[0] not in rows:
                die("mcu.tsv: bad line: " + line)
            if f[1] != "ok":
                rows[f[0]]["mcu"] = {"image_failed": "image did not build", "not_bit_exact": "not bit-exact"}.get(f[1], f[1])
                continue
            # ok board steps min median p99 max mean | obs all rest
            bar = f.index("|")
            rows[f[0]]["mcu"] = {"steps": int(f[3]), "median": float(f[5]), "max": float(f[7]),
                                "model": float(f[bar + 2]), "rest": float(f[bar + 3])}
    return [rows[k] for k in order]


def fit(points):
    """Least squares of log y = log a + b log n: (b, a, r^2), or None for fewer than 3 points."""
    pts = [(math.log(n), math.log(y)) for n, y in points if y and y > 0]
    if len(pts) < 3:
        return None
    k = len(pts)
    mx = sum(p[0] for p in pts) / k
    my = sum(p[1] for p in pts) / k
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    syy = sum((p[1] - my) ** 2 for p in pts)
    b = sxy / sxx
    a = math.exp(my - b * mx)
    r2 = 1.0 if syy == 0 else (sxy * sxy) / (sxx * syy)
    return b, a, r2


def thousands(v):
    return "{:,.0f}".format(v).replace(",", " ")


def series(rows):
    """name, unit, value-of-row: the costs that are fitted and plotted."""
    def host(key):
        return lambda r: r["host"][key] if r["host"] else None

    def mcu(key):
        return lambda r: r["mcu"][key] if isinstance(r["mcu"], dict) else None
    return [
        ("generator wall time", "ms", lambda r: r["gen_ms"]),
        ("observer_terms ops", "ops", lambda r: r["ot_d"]),
        ("observer_and_model_terms ops", "ops", lambda r: r["omt_d"]),
        ("observer_terms_fx ops", "ops", lambda r: r["ot_fx"]),
        ("observer_and_model_terms_fx ops", "ops", lambda r: r["omt_fx"]),
        ("observer_terms_fx bound", "N m", lambda r: r["ot_bound"]),
        ("observer_and_model_terms_fx bound", "N m", lambda r: r["omt_bound"]),
        ("widest proven range, observer_terms_fx", "N m or N m s", lambda r: r["ot_range"]),
        ("host step, fixed point", "ns", host("fixed")),
        ("host step, double", "ns", host("double")),
        ("M4F step", "instructions", mcu("median")),
        ("M4F observer_and_model_terms_fx", "instructions", mcu("model")),
    ]


def report(work):
    rows = read_rows(work)
    randoms = [r for r in rows if r["robot"].startswith("random")]
    print()
    print("| robot | n | base params | generator (derivation) | observer_terms ops, double / fixed | "
          "observer_and_model_terms ops, double / fixed | bound observer_terms_fx | bound observer_and_model_terms_fx | "
          "widest proven range, observer_terms_fx | largest torque limit | "
          "host step fixed / double | M4F step median (max) | M4F model function / rest | bench build |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        h = r["host"]
        if h:
            double = thousands(h["double"]) + " ns" if h["double"] is not None else "not built"
            host = "%s ns / %s" % (thousands(h["fixed"]), double)
            if h["faults"] not in (("0", "0"), ("0", "none")):
                host += " (fault bits %s / %s)" % h["faults"]
            # the shipped robots' models are compiled with BUILD_DIR's own programs
            build = ("%d s" % h["build_s"] + (" (fixed only)" if h["double"] is None else "")
                     if r["robot"].startswith("random") else "")
        else:
            host, build = "not measured", ""
        m = r["mcu"]
        if isinstance(m, dict):
            mcu = "%s (%s)" % (thousands(m["median"]), thousands(m["max"]))
            split = "%s / %s" % (thousands(m["model"]), thousands(m["rest"]))
        else:
            mcu, split = m, ""
        print("| %s | %d | %d | %s ms (%.3g s) | %s / %s | %s / %s | %.3g | %.3g | %.3g | %.4g | %s | %s | %s | %s |" % (
            r["robot"], r["n"], r["base"], thousands(r["gen_ms"]), r["deriv_s"], thousands(r["ot_d"]),
            thousands(r["ot_fx"]), thousands(r["omt_d"]), thousands(r["omt_fx"]), r["ot_bound"], r["omt_bound"],
            r["ot_range"], r["torque"], host, mcu, split, build))
    print()
    if randoms:
        lo = min(r["n"] for r in randoms)
        hi = max(r["n"] for r in randoms)
        upper = [r for r in randoms if r["n"] >= (lo + hi + 1) // 2]
        ulo = min(r["n"] for r in upper)
        print("Fitted exponent b of cost ~ a n^b (least squares on log-log, the random arms; r^2 of the fit):")
        print()
        print("| cost | unit | b, n = %d to %d | r^2 | b, n = %d to %d | r^2 | a (n = %d to %d) |" % (lo, hi, ulo, hi, lo, hi))
        print("|---|---|---|---|---|---|---|")
        for name, unit, get in series(rows):
            all_fit = fit([(r["n"], get(r)) for r in randoms])
            up_fit = fit([(r["n"], get(r)) for r in upper])
            if not all_fit:
                print("| %s | %s | not measured | | | | |" % (name, unit))
                continue
            up = ("%.2f | %.3f" % (up_fit[0], up_fit[2])) if up_fit else "| "
            print("| %s | %s | %.2f | %.3f | %s | %.3g |" % (name, unit, all_fit[0], all_fit[2], up, all_fit[1]))
        print()
    plot(work, rows)


def plot(work, rows):
    """WORK/scaling.dat (one block per series), scaling.gp; scaling.png and a text rendering."""
    names = series(rows)
    randoms = sorted((r for r in rows if r["robot"].startswith("random")), key=lambda r: r["n"])
    shipped = [r for r in rows if not r["robot"].startswith("random")]
    dat = os.path.join(work, "scaling.dat")
    with open(dat, "w") as out:
        for name, unit, get in names:
            out.write("# %s (%s): n value robot\n" % (name, unit))
            for group in (randoms, shipped):
                for r in group:
                    v = get(r)
                    out.write("%d %s %s\n" % (r["n"], "%.6g" % v if v else "NaN", r["robot"]))
                out.write("\n\n")
    # Block 2k: series k's random arms; 2k+1: the shipped robots.
    panels = [("generator wall time, ms", [0]),
              ("operation counts", [1, 2, 3, 4]),
              ("proven bounds and widest proven range", [5, 6, 7]),
              ("host time per step, ns", [8, 9]),
              ("M4F instructions per step", [10, 11])]
    gp = os.path.join(work, "scaling.gp")
    with open(gp, "w") as g:
        g.write("# Written by toolchain/scaling_report.py; rerun with: gnuplot %s\n" % gp)
        g.write("set terminal pngcairo noenhanced size 1500,900 font ',10'\nset output '%s'\n" % os.path.join(work, "scaling.png"))
        g.write("set multiplot layout 2,3 title 'tauguard: costs against the number of joints "
                "(lines: random arms; points: shipped robots)'\n")
        g.write("set logscale xy\nset xrange [1.8:13]\nset xtics (2,3,4,5,6,7,8,10,12)\nset key top left font ',8'\n"
                "set grid\nset xlabel 'joints n'\n"
                # gnuplot's default tic format prints decades of 1e8 as 100000000.0000002
                "set format y '%g'\n")
        for title, ks in panels:
            g.write("set title '%s'\n" % title)
            parts = []
            for i, k in enumerate(ks):
                label = names[k][0]
                parts.append("'%s' index %d using 1:2 with linespoints lt %d pt 7 ps 0.6 title '%s'" % (dat, 2 * k, i + 1, label))
                parts.append("'%s' index %d using 1:2 with points lt %d pt 4 ps 1.2 notitle" % (dat, 2 * k + 1, i + 1))
            g.write("plot " + ", \\\n     ".join(parts) + "\n")
        g.write("unset multiplot\n")
    ok = subprocess.run(["gnuplot", gp], capture_output=True, text=True)
    if ok.returncode != 0:
        die("gnuplot %s failed: %s" % (gp, ok.stderr.strip()))
    print("plot: %s (gnuplot script %s)" % (os.path.join(work, "scaling.png"), gp))
    # The text rendering: every cost over its own value at the smallest n, on one log-log chart.
    rel = os.path.join(work, "scaling_relative.dat")
    picked = [0, 4, 6, 8, 10]
    letters = "GFBHM"
    with open(rel, "w") as out:
        for k in picked:
            get = names[k][2]
            pts = [(r["n"], get(r)) for r in randoms if get(r)]
            for n, v in pts:
                out.write("%d %.6g\n" % (n, v / pts[0][1]))
            out.write("\n\n")
    cmds = ["set terminal dumb size 100,32 aspect 1", "set logscale xy", "set xrange [1.8:13]",
            "set xtics (2,3,4,6,8,10,12)", "set key top left", "set xlabel 'joints n (random arms)'",
            "set title 'cost relative to n = 2, log-log'"]
    parts = []
    for i, k in enumerate(picked):
        parts.append("'%s' index %d using 1:2 with linespoints pt '%s' title '%s'" % (rel, i, letters[i], names[k][0]))
    cmds.append("plot " + ", ".join(parts))
    text = subprocess.run(["gnuplot", "-e", "; ".join(cmds)], capture_output=True, text=True)
    if text.returncode != 0:
        die("gnuplot (dumb) failed: " + text.stderr.strip())
    print("```")
    print("\n".join(line.rstrip() for line in text.stdout.splitlines() if line.strip()))
    print("```")


def main(argv):
    if len(argv) == 5 and argv[0] == "gen-line":
        gen_line(*argv[1:])
    elif len(argv) == 2 and argv[0] == "report":
        report(argv[1])
    else:
        die("usage: scaling_report.py gen-line ROBOT BEST_MS SUMMARY.txt REPORT.json | report WORK")


if __name__ == "__main__":
    main(sys.argv[1:])
