#!/usr/bin/env bash
# Determinism, end to end: the same seeded match twice gives byte-identical
# replays, clean and under each fault that draws from the seed (sensing
# dropouts and noise, the knock, the sweeper). Usage: determinism_test.sh
# LYNXSTACK
set -euo pipefail
lynxstack=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for fault in none dropouts noise knock sweeper; do
  for run in a b; do
    "$lynxstack" match --seed 7 --duration 20 --sensing camera --fault "$fault" \
      --replay "$work/$fault.$run.jsonl" >/dev/null
  done
  if ! cmp "$work/$fault.a.jsonl" "$work/$fault.b.jsonl"; then
    echo "determinism: fault $fault: the two replays of seed 7 differ" >&2
    exit 1
  fi
  echo "fault $fault: $(wc -c <"$work/$fault.a.jsonl") bytes, identical"
done
# A different seed gives a different match (the check can fail).
"$lynxstack" match --seed 8 --duration 20 --sensing camera --replay "$work/other.jsonl" >/dev/null
if cmp -s "$work/none.a.jsonl" "$work/other.jsonl"; then
  echo "determinism: seeds 7 and 8 gave the same replay" >&2
  exit 1
fi
