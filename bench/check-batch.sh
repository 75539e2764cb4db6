#!/usr/bin/env bash
# llum check --batch over the test pairs of tests/data/check/ (one folder each, as a class's
# submissions), RUNS times: the wall time of each run, its seconds per submission, and the
# verdicts (which must not change between runs). Issue 10's target: <= 3 s a submission on
# a 2-core machine.
#
#   bench/check-batch.sh        # BUILD_DIR=build, RUNS=3, JOBS=0 (one submission per core)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
RUNS=${RUNS:-3}
JOBS=${JOBS:-0}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
n=$(find tests/data/check -mindepth 1 -maxdepth 1 -type d | wc -l)
echo "llum check --batch tests/data/check: $n submissions, --jobs $JOBS, $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
times=()
for r in $(seq "$RUNS"); do
  start=$(date +%s.%N)
  "$BUILD_DIR/llum" check --batch tests/data/check --out "$out/run$r" --jobs "$JOBS" > "$out/run$r.txt" 2>&1 || true
  end=$(date +%s.%N)
  t=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  times+=("$t")
  printf 'run %d: %.1f s, %.2f s a submission; %s\n' "$r" "$t" "$(awk -v t="$t" -v n="$n" 'BEGIN { print t / n }')" \
    "$(cut -d, -f2 "$out/run$r/report.csv" | tail -n +2 | sort | uniq -c | tr -s ' ' | tr '\n' ' ')"
  if [ "$r" -gt 1 ] && ! cmp -s <(cut -d, -f1-4 "$out/run1/report.csv") <(cut -d, -f1-4 "$out/run$r/report.csv"); then
    echo "check-batch.sh: run $r's verdicts differ from run 1's" >&2
    exit 1
  fi
done
median=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (RUNS + 1) / 2 ))p")
printf 'median %.1f s, %.2f s a submission\n' "$median" "$(awk -v t="$median" -v n="$n" 'BEGIN { print t / n }')"
