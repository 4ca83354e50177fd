#!/usr/bin/python3
"""Markdown tables from `lynxstack bench match --json --per-match` outputs.

    scripts/match_tables.py FILE.json...

One row per file in each table: scores with their spread, blocks, white
faces, towers, interceptions, every failure counted, wall time. Standard
library only (Debian's python3).
"""
import json
import statistics
import sys


def pm(d, key, digits=1):
    v = d[key]
    return f"{v['mean']:.{digits}f} +/- {v['std']:.{digits}f}"


def setting(d):
    return f"{d['red']} vs {d['blue']}, {d['sensing']}, {d['blocks']}, {d['duration_s']:g} s"


def teams(d):
    """The teams that play, as (colour, summary)."""
    return [(c, d[c + '_team']) for c in ('red', 'blue') if d[c] != 'none']


def main(paths):
    runs = []
    for p in paths:
        with open(p) as f:
            runs.append((p, json.load(f)))

    print('| setting | team | score (mean +/- std) | min / median / max | blocks | static / dynamic '
          '| white up | stack height (mm) | towers standing | last place (s) |')
    print('|---|---|---|---|---|---|---|---|---|---|')
    for _, d in runs:
        for colour, t in teams(d):
            s = t['score']
            print(f"| {setting(d)} | {colour} {d[colour]} | {pm(t, 'score')} | "
                  f"{s['min']:.0f} / {s['median']:.0f} / {s['max']:.0f} | {pm(t, 'blocks', 2)} | "
                  f"{t['static_blocks']['mean']:.2f} / {t['dynamic_blocks']['mean']:.2f} | "
                  f"{pm(t, 'white_up', 2)} | {pm(t, 'stack_height_mm', 0)} | "
                  f"{t['towers_standing']} / {d['matches']} | {pm(t, 'last_place_s')} |")
    print()

    print('| setting | red wins | blue wins | ties | margin red - blue (mean +/- std) | min / max '
          '| arm contacts | blocks out of play | wall time median / max (s) |')
    print('|---|---|---|---|---|---|---|---|---|')
    for _, d in runs:
        m = [r['red_score'] - r['blue_score'] for r in d['per_match']]
        w = d['wall_time_s']
        print(f"| {setting(d)} | {d['red_wins']} | {d['blue_wins']} | {d['ties']} | "
              f"{statistics.mean(m):.1f} +/- {statistics.pstdev(m):.1f} | {min(m)} / {max(m)} | "
              f"{d['arm_contacts']} | {d['blocks_out_of_play']} | {w['median']:.2f} / {w['max']:.2f} |")
    print()

    print('| setting | team | picks ok / tried | interceptions lifted / closed / started '
          '| places ok / tried | drops | towers toppled | towers begun | picks from the goal | nudges ok / tried | backed off '
          '| stalls > 5 s | stopped with blocks left | safe holds | failed skills |')
    print('|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|')
    for _, d in runs:
        for colour, t in teams(d):
            print(f"| {setting(d)} | {colour} {d[colour]} | {t['picks_succeeded']} / {t['picks_attempted']} | "
                  f"{t['interceptions_succeeded']} / {t['interceptions_closed']} / "
                  f"{t['interceptions_attempted']} | {t['places_succeeded']} / {t['places_attempted']} | "
                  f"{t['drops']} | {t['towers_toppled']} | {t['towers_started']} | {t.get('goal_picks', 0)} | "
                  f"{t.get('nudges_succeeded', 0)} / {t.get('nudges_attempted', 0)} | "
                  f"{t['collisions_backed_off']} | {t['stalls_over_5s']} | "
                  f"{t.get('stopped_with_blocks_left', '-')} | {t['safe_holds']} | "
                  f"{t['skill_failures']} |")
    print()

    for _, d in runs:
        for colour, t in teams(d):
            kinds = t['failures_by_kind']
            if not kinds:
                continue
            listed = '; '.join(f"{n} x {k}" for k, n in kinds.items())
            print(f"- {setting(d)}, {colour} {d[colour]}: {listed}")


if __name__ == '__main__':
    if len(sys.argv) < 2:
        sys.stderr.write('usage: match_tables.py FILE.json...\n')
        sys.exit(2)
    main(sys.argv[1:])
