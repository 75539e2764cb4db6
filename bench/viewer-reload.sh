#!/usr/bin/env bash
# The "yours" view's hot reload (docs/viewer.md): the time from a change of the student's
# fragment shader on disk to the new program drawing, as `llum view` prints it ("... s after
# the change on disk"), RUNS times, each under an X server of its own (xvfb-run); the median
# and the load. The 1 s target is checked here, not in a test: a test's wall-clock bound
# fails on a loaded machine.
#
#   bench/viewer-reload.sh [BUILD_DIR]      # RUNS=5 by default
set -euo pipefail
cd "$(dirname "$0")/.."
llum=$(realpath "${1:-build}/llum")
RUNS=${RUNS:-5}
pairs=tests/data/check
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "hot reload of llum view --shaders, $RUNS runs; load $(cut -d' ' -f1-3 /proc/loadavg)"
times=()
for r in $(seq "$RUNS"); do
  d="$tmp/$r"
  mkdir -p "$d"
  cp "$pairs/phong/student.vert" "$d/mine.vert"
  cp "$pairs/phong/student.frag" "$d/mine.frag"
  printf 'shaders %s/mine.vert %s/mine.frag\nscreenshot %s/before.png\nwait-reload\nquit\n' \
    "$d" "$d" "$d" > "$d/script.txt"
  xvfb-run -a -s "-screen 0 1280x1024x24" "$llum" view --size 480x160 --script "$d/script.txt" \
    > "$d/out.txt" 2>&1 &
  viewer=$!
  for _ in $(seq 600); do [ -f "$d/before.png" ] && break; sleep 0.05; done
  sleep 0.1
  cp "$pairs/light-not-in-eye-space/student.frag" "$d/mine.frag"
  wait "$viewer" || { echo "viewer-reload.sh: run $r failed:" >&2; cat "$d/out.txt" >&2; exit 1; }
  t=$(grep -o '[0-9.]* s after the change on disk' "$d/out.txt" | head -1 | cut -d' ' -f1)
  [ -n "$t" ] || { echo "viewer-reload.sh: run $r printed no reload time:" >&2; cat "$d/out.txt" >&2; exit 1; }
  echo "run $r: $t s"
  times+=("$t")
done
median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}')
echo "median: $median s (target 1 s)"
awk -v m="$median" 'BEGIN { exit !(m < 1.0) }' || { echo "over the 1 s target"; exit 1; }
