#!/usr/bin/env bash
# Whether two builds play the same matches: each plays the same seeded
# matches, writing every replay, and the replays are compared byte for byte.
# A change that should not change behaviour (a move, a rename, a split) is
# checked so: build the commit before it in a worktree, then
#
#   scripts/same_replays.sh play OLD/build/bin/lynxstack /tmp/old
#   scripts/same_replays.sh play build/bin/lynxstack /tmp/new
#   scripts/same_replays.sh compare /tmp/old /tmp/new
#
# The settings, 20 seeds each (--first/--last to change the range):
#   camera   optimal vs seed, camera sensing
#   exact    optimal vs seed, exact sensing
#   self     optimal vs optimal, camera sensing
#   script   the example team script (examples/team_final/final.py) vs seed,
#            lockstep clock, Debian's python3
#   sweeper  optimal vs the sweeper (races, abandoned approaches, back-offs)
#   rammer   optimal vs the rammer (collisions, failed plans, retreats)
# A replay holds every body's pose at every tick, the controllers' beliefs,
# every skill with its outcome and the final score; no wall time. compare
# exits 0 when every replay of one directory has a byte-identical twin in
# the other (and the same set of files), 1 otherwise, naming each that
# differs.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)

usage() {
  echo "usage: same_replays.sh play LYNXSTACK OUT_DIR [--first N] [--last N] | compare DIR_A DIR_B" >&2
  exit 2
}

play() {
  local exe=$1 out=$2
  shift 2
  local first=1 last=20
  while (($#)); do
    case "$1" in
      --first) first=$2; shift 2 ;;
      --last) last=$2; shift 2 ;;
      *) usage ;;
    esac
  done
  [ -x "$exe" ] || { echo "same_replays.sh: $exe is not an executable" >&2; exit 2; }
  mkdir -p "$out"
  local script="$here/examples/team_final/final.py"
  local -A settings=(
    [camera]="--red optimal --blue seed --sensing camera"
    [exact]="--red optimal --blue seed --sensing exact"
    [self]="--red optimal --blue optimal --sensing camera"
    [script]="--red script:$script --blue seed --sensing camera --clock lockstep --python /usr/bin/python3"
    [sweeper]="--red optimal --blue sweeper --sensing camera"
    [rammer]="--red optimal --blue rammer --sensing camera"
  )
  local name seed
  for name in camera exact self script sweeper rammer; do
    for ((seed = first; seed <= last; ++seed)); do
      # shellcheck disable=SC2086  # the settings are words
      "$exe" match ${settings[$name]} --seed "$seed" --replay "$out/$name-$seed.jsonl" >/dev/null
    done
    echo "same_replays.sh: $name, seeds $first-$last: $out"
  done
}

compare() {
  local a=$1 b=$2 differ=0 n=0 f
  for f in "$a"/*.jsonl; do
    n=$((n + 1))
    if [ ! -f "$b/$(basename "$f")" ]; then
      echo "only in $a: $(basename "$f")"
      differ=1
    elif ! cmp -s "$f" "$b/$(basename "$f")"; then
      echo "differs: $(basename "$f")"
      differ=1
    fi
  done
  for f in "$b"/*.jsonl; do
    [ -f "$a/$(basename "$f")" ] || { echo "only in $b: $(basename "$f")"; differ=1; }
  done
  if ((differ)); then
    echo "same_replays.sh: the replays differ" >&2
    return 1
  fi
  echo "same_replays.sh: all $n replays byte-identical"
}

case "${1:-}" in
  play) (($# >= 3)) || usage; shift; play "$@" ;;
  compare) (($# == 3)) || usage; compare "$2" "$3" ;;
  *) usage ;;
esac
