# The setup and the timed runs that bench/check-batch.sh and bench/check-class.sh share
# (sourced, not run): the settings from the environment, a scratch folder removed at the end,
# and bench_runs, which checks one batch RUNS times.
#
#   BUILD_DIR (build), RUNS (3), JOBS (0: one submission per core)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BUILD_DIR=${BUILD_DIR:-build}
RUNS=${RUNS:-3}
JOBS=${JOBS:-0}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
trap 'exit 130' INT TERM

# The categories of one run's OUT folder, "N category" each: report.csv's verdict column
# unless the script defines its own bench_categories first.
if ! declare -F bench_categories > /dev/null; then
  bench_categories() {
    cut -d, -f2 "$1/report.csv" | tail -n +2 | sort | uniq -c | tr -s ' ' | tr '\n' ' '
  }
fi

# bench_runs NAME INPUT N COLUMNS: `llum check --batch INPUT` RUNS times, each into
# $work/run<r>; prints each run's wall time, seconds a submission (of N), the peak resident
# memory of its largest process and its categories, fails when a run's report.csv columns
# COLUMNS (cut -f) differ from run 1's, and prints the median.
bench_runs() {
  local name=$1 input=$2 n=$3 columns=$4 r start end t
  echo "llum check --batch $name: $n submissions, --jobs $JOBS, $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
  local times=()
  for r in $(seq "$RUNS"); do
    start=$(date +%s.%N)
    /usr/bin/time -f '%M' -o "$work/mem$r" "$BUILD_DIR/llum" check --batch "$input" \
      --out "$work/run$r" --jobs "$JOBS" > "$work/run$r.txt" 2>&1 || true
    end=$(date +%s.%N)
    t=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
    times+=("$t")
    printf 'run %d: %.1f s, %.2f s a submission, peak %d MiB (largest process); load %s; %s\n' \
      "$r" "$t" "$(awk -v t="$t" -v n="$n" 'BEGIN { print t / n }')" \
      $(( $(tail -1 "$work/mem$r") / 1024 )) "$(cut -d' ' -f1-3 /proc/loadavg)" \
      "$(bench_categories "$work/run$r")"
    if [ "$r" -gt 1 ] && ! cmp -s <(cut -d, -f"$columns" "$work/run1/report.csv") \
        <(cut -d, -f"$columns" "$work/run$r/report.csv"); then
      echo "$(basename "$0"): run $r's verdicts differ from run 1's" >&2
      exit 1
    fi
  done
  local median
  median=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (RUNS + 1) / 2 ))p")
  printf 'median %.1f s, %.2f s a submission\n' "$median" \
    "$(awk -v t="$median" -v n="$n" 'BEGIN { print t / n }')"
}
