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
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
N=${N:-300}
RUNS=${RUNS:-3}
JOBS=${JOBS:-0}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
trap 'exit 130' INT TERM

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

echo "llum check --batch: a class of $N submissions, --jobs $JOBS, $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
times=()
for r in $(seq "$RUNS"); do
  start=$(date +%s.%N)
  /usr/bin/time -f '%M' -o "$work/mem$r" "$BUILD_DIR/llum" check --batch "$class" \
    --out "$work/run$r" --jobs "$JOBS" > "$work/run$r.txt" 2>&1 || true
  end=$(date +%s.%N)
  t=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  times+=("$t")
  cats=$(python3 - "$work/run$r/rows" <<'EOF'
import glob, json, sys, collections
c = collections.Counter()
for f in glob.glob(sys.argv[1] + "/*.json"):
    j = json.load(open(f))
    c["no-pair" if j.get("no_pair") else ("error" if j["error"] else j["report"]["verdict"])] += 1
print(" ".join(f"{n} {k}" for k, n in sorted(c.items())))
EOF
)
  printf 'run %d: %.1f s, %.2f s a submission, peak %d MiB (largest process); %s\n' "$r" "$t" \
    "$(awk -v t="$t" -v n="$N" 'BEGIN { print t / n }')" $(( $(tail -1 "$work/mem$r") / 1024 )) "$cats"
  if [ "$r" -gt 1 ] && ! cmp -s <(cut -d, -f1-2 "$work/run1/report.csv") <(cut -d, -f1-2 "$work/run$r/report.csv"); then
    echo "check-class.sh: run $r's verdicts differ from run 1's" >&2
    exit 1
  fi
done
median=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (RUNS + 1) / 2 ))p")
printf 'median %.1f s, %.2f s a submission\n' "$median" "$(awk -v t="$median" -v n="$N" 'BEGIN { print t / n }')"
python3 - "$work/run1/rows" <<'EOF'
import glob, json, sys
s = sorted(json.load(open(f)).get("seconds", 0.0) for f in glob.glob(sys.argv[1] + "/*.json"))
print(f"one submission's own time (run 1): median {s[len(s) // 2]:.2f} s, "
      f"90th percentile {s[int(len(s) * 0.9)]:.2f} s, longest {s[-1]:.2f} s")
EOF
