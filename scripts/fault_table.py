#!/usr/bin/python3
"""docs/HARDENING.md's fault tables from `lynxstack trials --fault` batches.

    scripts/fault_table.py match DIR_none DIR_dropouts ...
    scripts/fault_table.py intercept DIR_none DIR_dropouts ...

Each DIR is a trials --out directory (its settings.json names the fault).
Prints a Markdown table, one row per directory, the first taken as the
clean run the others are compared with. Debian's python3 only (csv, json).
"""
import csv
import json
import statistics
import sys
from pathlib import Path


def rows(d):
    with open(Path(d) / "trials.csv", newline="") as f:
        return list(csv.DictReader(f))


def fault(d):
    return json.loads((Path(d) / "settings.json").read_text()).get("fault", "none")


def num(r, k):
    return float(r[k]) if r[k] != "" else None


def mean_std(xs):
    xs = [x for x in xs if x is not None]
    if not xs:
        return "-"
    s = statistics.stdev(xs) if len(xs) > 1 else 0.0
    return f"{statistics.mean(xs):.1f} +/- {s:.1f}"


def unfinished(rs):
    return sum(r["status"] != "ok" for r in rs)


def match_table(dirs):
    print("| fault | trials | score | vs clean | won | blocks | interceptions lifted / attempted | drops | towers standing | stalled > 5 s | idle > 5 s | collisions backed off | commands held | not ok |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    clean = None
    for d in dirs:
        rs = rows(d)
        scores = [num(r, "score") for r in rs]
        m = statistics.mean(scores)
        clean = m if clean is None else clean
        won = sum(num(r, "score") > num(r, "opponent_score") for r in rs)
        att = sum(int(r["interceptions_attempted"] or 0) for r in rs)
        ok = sum(int(r["interceptions_succeeded"] or 0) for r in rs)
        print(f"| {fault(d)} | {len(rs)} | {mean_std(scores)} (median {statistics.median(scores):.0f}, "
              f"min {min(scores):.0f}) | {m - clean:+.1f} | {won} | {mean_std([num(r, 'blocks') for r in rs])} | "
              f"{ok} / {att} ({100.0 * ok / max(att, 1):.0f} %) | {sum(int(r['drops'] or 0) for r in rs)} | "
              f"{sum(r['tower_standing'] == '1' for r in rs)} | "
              f"{sum(num(r, 'longest_stall_s') > 5.0 for r in rs)} | "
              f"{sum(num(r, 'longest_idle_s') > 5.0 for r in rs)} | "
              f"{sum(int(r['collisions'] or 0) for r in rs)} | {sum(int(r['safe_holds'] or 0) for r in rs)} | "
              f"{unfinished(rs)} |")


def intercept_table(dirs):
    print("| fault | trials | lifted | vs clean | time to grasp (s) | rate error RMS (rad/s) | commands held | not ok |")
    print("|---|---|---|---|---|---|---|---|")
    clean = None
    for d in dirs:
        rs = rows(d)
        lifted = sum(r["lifted"] == "1" for r in rs)
        rate = 100.0 * lifted / len(rs)
        clean = rate if clean is None else clean
        errors = []
        for r in rs:
            est, true = num(r, "omega_estimate_rad_per_s"), num(r, "rate_rad_per_s")
            if est is not None and r["lifted"] == "1":
                errors.append(est - true)
        rms = f"{(sum(e * e for e in errors) / len(errors)) ** 0.5:.4f}" if errors else "-"
        print(f"| {fault(d)} | {len(rs)} | {lifted} ({rate:.1f} %) | {rate - clean:+.1f} points | "
              f"{mean_std([num(r, 'time_to_grasp_s') for r in rs])} | {rms} | "
              f"{sum(int(r['safe_holds'] or 0) for r in rs)} | {unfinished(rs)} |")


if __name__ == "__main__":
    if len(sys.argv) < 3 or sys.argv[1] not in ("match", "intercept"):
        sys.exit("usage: fault_table.py match|intercept DIR...")
    (match_table if sys.argv[1] == "match" else intercept_table)(sys.argv[2:])
