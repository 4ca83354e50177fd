#!/usr/bin/python3
"""One markdown row per team: two versions' matches on the same seeds, paired.

    scripts/paired_scores.py LABEL BEFORE.json AFTER.json [TEAM]

BEFORE and AFTER are `lynxstack bench match --json --per-match` outputs of
the same settings and seeds, by two versions. For TEAM (red, blue or both,
the default: each team that `optimal` plays) the row gives the score before
and after (mean +/- std, min), the paired difference after - before (mean
+/- its standard error over the seeds), the seeds better / worse / same,
the matches won before -> after and the interceptions lifted / started.
Standard library only (Debian's python3).
"""
import json
import math
import statistics
import sys


def load(path):
    with open(path) as f:
        return json.load(f)


def row(label, before, after, colour):
    b = {m['seed']: m for m in before['per_match']}
    a = {m['seed']: m for m in after['per_match']}
    seeds = sorted(set(a) & set(b))
    if len(seeds) != len(a) or len(seeds) != len(b):
        sys.exit(f'paired_scores.py: {label}: the two runs played different seeds')
    key = colour + '_score'
    sb = [b[s][key] for s in seeds]
    sa = [a[s][key] for s in seeds]
    d = [x - y for x, y in zip(sa, sb)]
    se = statistics.stdev(d) / math.sqrt(len(d)) if len(d) > 1 else 0.0
    better = sum(1 for v in d if v > 0)
    worse = sum(1 for v in d if v < 0)
    won = [sum(1 for s in seeds if r[s]['winner'] == colour) for r in (b, a)]

    def icpt(run):
        t = run[colour + '_team']
        return f"{t['interceptions_succeeded']} / {t['interceptions_attempted']}"

    def score(v):
        return f'{statistics.mean(v):.1f} +/- {statistics.pstdev(v):.1f} ({min(v)})'

    print(f'| {label} ({colour}) | {len(seeds)} | {score(sb)} | {score(sa)} | '
          f'{statistics.mean(d):+.1f} +/- {se:.1f} | {better} / {worse} / {len(d) - better - worse} | '
          f'{won[0]} -> {won[1]} | {icpt(before)} -> {icpt(after)} |')


def main(argv):
    if len(argv) not in (4, 5):
        sys.exit(__doc__.strip().splitlines()[2].strip())
    label, before, after = argv[1], load(argv[2]), load(argv[3])
    colours = [argv[4]] if len(argv) == 5 else [
        c for c in ('red', 'blue') if after[c] == 'optimal']
    for c in colours:
        row(label, before, after, c)


if __name__ == '__main__':
    main(sys.argv)
