#!/usr/bin/env bash
# One `llum check` a pair, as a student runs it (a process of its own: llum's reference and
# variant images are drawn for it, nothing shared): for each pair its wall time, its CPU time
# (user + sys, the children's included: it depends less on the machine's load than the wall
# time) and where the time goes (LLUM_CHECK_TIMES: each stage's wall time), with the load
# before and after. The target: 2 s a pair.
#
#   bench/check-times.sh [PAIR_DIR...]   # BUILD_DIR=build; default: four pairs of tests/data
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BUILD_DIR=${BUILD_DIR:-build}
pairs=("$@")
if [ ${#pairs[@]} -eq 0 ]; then
  pairs=(tests/data/check/phong tests/data/check/gouraud tests/data/check-program/tres-errors
    tests/data/check-program/dos-focus-dos-errors)
fi
echo "llum check, one process a pair, $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
total_wall=0
total_cpu=0
for p in "${pairs[@]}"; do
  exercise=()
  [ -f "$p/exercise.json" ] && exercise=(--exercise "$p/exercise.json")
  out=$(mktemp)
  /usr/bin/time -f '%e %U %S' -o "$out.time" env LLUM_CHECK_TIMES=1 \
    "$BUILD_DIR/llum" check "$p/student.vert" "$p/student.frag" "${exercise[@]}" > "$out" 2>&1 || true
  read -r wall user sys < <(tail -1 "$out.time") # after "Command exited with ..." when it fails
  cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')
  printf '%-45s %6.2f s wall  %5.2f s cpu (user %.2f + sys %.2f)  %s\n' "$p" "$wall" "$cpu" \
    "$user" "$sys" "$(tail -1 "$out")"
  grep '^llum check: times:' "$out" | sed 's/^/    /' || true
  total_wall=$(awk -v a="$total_wall" -v b="$wall" 'BEGIN { print a + b }')
  total_cpu=$(awk -v a="$total_cpu" -v b="$cpu" 'BEGIN { print a + b }')
  rm -f "$out" "$out.time"
done
printf 'mean: %.2f s wall, %.2f s cpu a pair (%d pairs); load %s\n' \
  "$(awk -v t="$total_wall" -v n="${#pairs[@]}" 'BEGIN { print t / n }')" \
  "$(awk -v t="$total_cpu" -v n="${#pairs[@]}" 'BEGIN { print t / n }')" "${#pairs[@]}" \
  "$(cut -d' ' -f1-3 /proc/loadavg)"
