#!/usr/bin/env bash
# A class of N submissions (default 300) as Moodle downloads them, made from the test pairs of
# tests/data/check/ (nothing of it committed): correct pairs, pairs with mistakes, pairs that
# do not compile or link or hang, and submissions without a usable pair (an empty folder, a
# lone .frag, a skeleton-less pair of .bak copies), in Moodle 4.1 folders
# (`Alumne 001_100001_assignsubmission_file`). `llum check --batch` checks it RUNS times: the
# wall time of each run, its seconds a submission, the peak memory of its largest process, and
# the categories (which must not change between runs); then the median, and the median and
# the 90th percentile of one submission's own time (report.csv's rows, OUT/rows/*.json).
#
#   bench/check-class.sh     # BUILD_DIR=build, N=300, RUNS=3, JOBS=0 (one submission per core)
#   KEEP=DIR bench/check-class.sh   # run 1's --out kept in DIR (for bench/check-report.sh)
#   (bench/check-common.sh holds what it shares with bench/check-batch.sh)

# The categories from OUT/rows/*.json (a row without a pair is "no-pair", not its verdict).
bench_categories() {
  python3 - "$1/rows" <<'PY'
import glob, json, sys, collections
c = collections.Counter()
for f in glob.glob(sys.argv[1] + "/*.json"):
    j = json.load(open(f))
    c["no-pair" if j.get("no_pair") else ("error" if j["error"] else j["report"]["verdict"])] += 1
print(" ".join(f"{n} {k}" for k, n in sorted(c.items())))
PY
}
source "$(dirname "$0")/check-common.sh"
N=${N:-300}

# The pairs by kind, each drawn in turn: 12 in 20 with mistakes, 4 correct, 2 that do not
# compile or link, 1 that hangs (its budget) and 1 without a usable pair.
mistaken=(normal-matrix three-mistakes two-mistakes light-not-in-eye-space specular-without-gate
  wrong-formula normal-not-renormalized ambient-per-light light-times-model specular-white
  gouraud-light-not-in-eye-space lambert-plus-phong)
correct=(phong gouraud phong-lights camera-light)
broken=(compile-error link-error)
class="$work/class"
mkdir -p "$class"
for i in $(seq 1 "$N"); do
  dir=$(printf '%s/Alumne %03d_%d_assignsubmission_file' "$class" "$i" $((100000 + i)))
  mkdir -p "$dir"
  k=$(( (i - 1) % 20 ))
  if [ $k -lt 12 ]; then pair=${mistaken[$(( (i / 20 + k) % ${#mistaken[@]} ))]}
  elif [ $k -lt 16 ]; then pair=${correct[$(( (i / 20 + k) % ${#correct[@]} ))]}
  elif [ $k -lt 18 ]; then pair=${broken[$(( k % 2 ))]}
  elif [ $k -eq 18 ]; then pair=infinite-loop
  else pair=""
  fi
  if [ -n "$pair" ]; then
    cp "tests/data/check/$pair/student.vert" "tests/data/check/$pair/student.frag" "$dir/"
  else
    case $(( (i / 20) % 3 )) in
      0) ;;                                                     # nothing handed in
      1) cp tests/data/check/phong/student.frag "$dir/" ;;      # a lone .frag
      2) cp tests/data/check/phong/student.vert "$dir/a.vert"    # two of each
         cp tests/data/check/phong/student.vert "$dir/b.vert"
         cp tests/data/check/phong/student.frag "$dir/a.frag"
         cp tests/data/check/gouraud/student.frag "$dir/b.frag" ;;
    esac
  fi
done

bench_runs "a class" "$class" "$N" 1-2
python3 - "$work/run1/rows" <<'EOF'
import glob, json, sys
s = sorted(json.load(open(f)).get("seconds", 0.0) for f in glob.glob(sys.argv[1] + "/*.json"))
print(f"one submission's own time (run 1): median {s[len(s) // 2]:.2f} s, "
      f"90th percentile {s[int(len(s) * 0.9)]:.2f} s, longest {s[-1]:.2f} s")
EOF
if [ -n "${KEEP:-}" ]; then
  rm -rf "$KEEP" && cp -r "$work/run1" "$KEEP" && echo "run 1's report kept in $KEEP"
fi
