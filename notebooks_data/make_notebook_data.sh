#!/usr/bin/env bash
# Regenerates the data the notebooks read (notebooks_data/trials/,
# notebooks_data/estimator/) with the built tools, then (with --figures)
# runs the notebooks and keeps their figures in notebooks_data/figures/.
#
#   bash notebooks_data/make_notebook_data.sh [--figures]
#
# About 8 minutes on 2 cores. Every trial is seeded: the rows come out the
# same on every run but for the timing columns.
set -euo pipefail
cd "$(dirname "$0")/.."
B=build/bin/lynxstack
out=notebooks_data/trials
rm -rf "$out"
# The seed report's match and untimed tests, both policies, on the report
# seeds (docs/RESULTS.md); the interception sweep on seeds 1-500.
for policy in optimal seed; do
  $B trials --test match --policy "$policy" --trials 50 --seed 2001 --out "$out/match_$policy" >/dev/null
  $B trials --test untimed --policy "$policy" --trials 50 --seed 2001 --out "$out/untimed_$policy" >/dev/null
done
$B trials --test intercept --trials 500 --seed 1 --out "$out/intercept" >/dev/null
mkdir -p notebooks_data/planner notebooks_data/estimator
$B bench ocp --problems 200 --seed 1 --solves-csv notebooks_data/planner/solves.csv >/dev/null
build/bin/bench_estimator_accuracy --logs 600 --seed 1 \
  --per-log notebooks_data/estimator/accuracy_per_log.csv >/dev/null
if [ "${1:-}" = "--figures" ]; then
  LYNXSTACK_SAVE_FIGURES=notebooks_data/figures bash notebooks_data/run_notebooks.sh
fi
