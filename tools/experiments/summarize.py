#!/usr/bin/env python3
"""Summarise `cecbs batch` CSVs of one experiment: a table on stdout and data files for gnuplot.

usage: summarize.py [--columns NAME,NAME,...] PREFIX X=CSV [X=CSV ...]

X is the experiment's variable for that CSV (a number such as an eta_max value, or a label).
Each CSV row's solution file (column `solution`, in the folder named like the CSV without
.csv, else beside the CSV) is read for the counters
the CSV does not carry (replans). Writes
  PREFIX_points.dat   one line per run with a plan: x sum_of_costs expanded runtime_s replans ratio
  PREFIX_summary.dat  one line per X: x runs solved median mean std min max (sum of costs),
                      median and mean expansions, median runtime, median lower bound,
                      median ratio, share of solved runs without a replan, mean replans
and prints the summary as a short Markdown table: the columns named by --columns (names as in
the header below; default: x, runs, solved, SoC median, SoC std, expanded median,
runtime median [s], ratio median). Runs with status solved_on_grid count as plans
(their costs are real) but are listed separately as `on grid`.
"""
import csv
import os
import re
import statistics
import sys

HEADER = ["x", "runs", "solved", "on grid", "SoC median", "SoC mean", "SoC std", "SoC min", "SoC max",
          "expanded median", "expanded mean", "runtime median [s]", "lower bound", "ratio median",
          "no replan", "replans mean"]
DEFAULT_COLUMNS = ["x", "runs", "solved", "SoC median", "SoC std", "expanded median", "runtime median [s]",
                   "ratio median"]
STAT_LINE = re.compile(r"^  ([a-z_]+): (\S+)$")


def solution_counters(path):
    counters = {}
    try:
        with open(path, encoding="utf-8") as f:
            in_stats = False
            for line in f:
                if line.startswith("statistics:"):
                    in_stats = True
                    continue
                if in_stats and not line.startswith("  "):
                    break
                m = STAT_LINE.match(line.rstrip("\n"))
                if in_stats and m:
                    try:
                        counters[m.group(1)] = float(m.group(2))
                    except ValueError:
                        pass
    except OSError:
        pass
    return counters


def median(v):
    return statistics.median(v) if v else float("nan")


def mean(v):
    return statistics.fmean(v) if v else float("nan")


def stdev(v):
    return statistics.stdev(v) if len(v) > 1 else 0.0


def read_runs(csv_path):
    runs = []
    # `cecbs batch -o DIR --csv DIR.csv` (common.sh) puts the solutions in DIR beside the CSV.
    base = os.path.dirname(os.path.abspath(csv_path))
    solutions = os.path.splitext(os.path.abspath(csv_path))[0]
    if not os.path.isdir(solutions):
        solutions = base
    with open(csv_path, newline="", encoding="utf-8") as f:
        for row in csv.DictReader(f):
            counters = solution_counters(os.path.join(solutions, row["solution"]))
            runs.append({
                "status": row["status"],
                "soc": float(row["sum_of_costs"]) if row["sum_of_costs"] else None,
                "expanded": float(row["high_level_expanded"] or 0),
                "runtime": float(row["runtime_s"] or 0),
                "lower_bound": float(row["lower_bound"] or 0),
                "ratio": float(row["ratio"]) if row["ratio"] else None,
                "replans": counters.get("replans", 0.0),
            })
    return runs


def fmt(v, digits=2):
    if isinstance(v, float) and v != v:
        return "-"
    return f"{v:.{digits}f}" if isinstance(v, float) else str(v)


def main(argv):
    args = argv[1:]
    shown = DEFAULT_COLUMNS
    if len(args) >= 2 and args[0] == "--columns":
        shown = args[1].split(",")
        args = args[2:]
    if len(args) < 2:
        sys.exit(__doc__)
    prefix = args[0]
    groups = []
    for arg in args[1:]:
        x, sep, path = arg.partition("=")
        if not sep:
            sys.exit(f"summarize.py: expected X=CSV, got '{arg}'")
        groups.append((x, read_runs(path)))
    header = HEADER
    unknown = [c for c in shown if c not in header]
    if unknown:
        sys.exit(f"summarize.py: unknown column(s) {unknown}; columns: {', '.join(header)}")
    rows = []
    with open(prefix + "_points.dat", "w", encoding="utf-8") as pts:
        pts.write("# x sum_of_costs expanded runtime_s replans ratio\n")
        for x, runs in groups:
            plans = [r for r in runs if r["soc"] is not None]
            solved = [r for r in runs if r["status"] == "solved"]
            on_grid = [r for r in runs if r["status"] == "solved_on_grid"]
            for r in plans:
                pts.write(f"{x} {r['soc']} {r['expanded']} {r['runtime']} {r['replans']} {r['ratio']}\n")
            soc = [r["soc"] for r in plans]
            rows.append([x, len(runs), len(solved), len(on_grid), median(soc), mean(soc), stdev(soc),
                         min(soc) if soc else float("nan"), max(soc) if soc else float("nan"),
                         median([r["expanded"] for r in plans]), mean([r["expanded"] for r in plans]),
                         median([r["runtime"] for r in runs]), median([r["lower_bound"] for r in runs]),
                         median([r["ratio"] for r in plans if r["ratio"] is not None]),
                         (sum(1 for r in solved if r["replans"] == 0) / len(solved)) if solved else float("nan"),
                         mean([r["replans"] for r in solved])])
    with open(prefix + "_summary.dat", "w", encoding="utf-8") as out:
        out.write("# " + " | ".join(header) + "\n")
        for row in rows:
            out.write(" ".join(fmt(v, 6) if isinstance(v, float) else str(v) for v in row) + "\n")
    picked = [header.index(c) for c in shown]
    print("| " + " | ".join(shown) + " |")
    print("|" + "---|" * len(shown))
    for row in rows:
        print("| " + " | ".join(fmt(row[i], 3 if i in (13, 14) else 2) for i in picked) + " |")


if __name__ == "__main__":
    main(sys.argv)
