#!/usr/bin/env bash
# llum check --batch over the test pairs of tests/data/check/ (one folder each, as a class's
# submissions), RUNS times: the wall time of each run, its seconds per submission, its peak
# memory, and the verdicts (which must not change between runs). Issue 10's target: <= 3 s a
# submission on a 2-core machine.
#
#   bench/check-batch.sh        # BUILD_DIR=build, RUNS=3, JOBS=0 (one submission per core)
source "$(dirname "$0")/check-common.sh"
n=$(find tests/data/check -mindepth 1 -maxdepth 1 -type d | wc -l)
bench_runs tests/data/check tests/data/check "$n" 1-4
