#!/usr/bin/env bash
# llum against glmark2's `shading` scene on the same model (glmark2's bunny) at the same size
# (800x600), on the same machine in one run: glmark2 under xvfb-run (it needs X even
# --off-screen), llum headless (EGL). Prints each measurement and the ratio
# llum FPS / glmark2 FPS per mode (>= 1: llum at least as fast).
#
#   bench/glmark2-compare.sh            # BUILD_DIR=build, RUNS=3, DURATION=5 (seconds per glmark2 run)
#
# glmark2 counts frames drawn back to back and swapped; llum's comparable figure is
# pipelined_frame_ms (frames back to back, one glFinish at the end); frame_ms (each frame
# finished) is shown beside. Needs glmark2-x11, glmark2-data, xvfb, xauth (scripts/setup.sh).
set -euo pipefail
BUILD_DIR=${BUILD_DIR:-build}
RUNS=${RUNS:-3}
DURATION=${DURATION:-5}
MODEL=/usr/share/glmark2/models/bunny.obj
LLUM="$BUILD_DIR/llum"
for tool in glmark2 xvfb-run python3; do
  command -v "$tool" >/dev/null || { echo "glmark2-compare: $tool is missing (apt-get install glmark2-x11 xvfb xauth)" >&2; exit 1; }
done
[ -x "$LLUM" ] || { echo "glmark2-compare: $LLUM is not built" >&2; exit 1; }

glmark_fps() { # mode
  xvfb-run -a -s "-screen 0 1024x768x24" glmark2 --off-screen -s 800x600 \
    -b "shading:shading=$1:model=bunny:duration=$DURATION" 2>/dev/null |
    sed -n 's/.*FPS: \([0-9.]*\).*/\1/p' | head -1
}

results=$(mktemp)
trap 'rm -f "$results"' EXIT
for run in $(seq "$RUNS"); do
  for mode in gouraud phong; do
    echo "glmark2 $run $mode $(glmark_fps "$mode")" >>"$results"
  done
  "$LLUM" bench "$MODEL" --width 800 --height 600 --frames 60 --json |
    python3 -c 'import json,sys; j=json.load(sys.stdin)
for m in ("gouraud","phong"): print("llum", '"$run"', m, j["pipelined_frame_ms"][m], j["frame_ms"][m])' >>"$results"
done
python3 - "$results" <<'PY'
import statistics, sys
g, lp, lf = {}, {}, {}
for line in open(sys.argv[1]):
    f = line.split()
    if f[0] == "glmark2" and len(f) > 3:
        g.setdefault(f[2], []).append(1000.0 / float(f[3]))
    elif f[0] == "llum":
        lp.setdefault(f[2], []).append(float(f[3]))
        lf.setdefault(f[2], []).append(float(f[4]))
print("mode     glmark2 ms (FPS)        llum back to back ms (FPS)   llum each finished ms   ratio llum/glmark2 FPS")
for m in ("gouraud", "phong"):
    gm, pm, fm = statistics.median(g[m]), statistics.median(lp[m]), statistics.median(lf[m])
    print(f"{m:8} {gm:7.2f} ({1000/gm:6.1f})        {pm:7.2f} ({1000/pm:6.1f})              {fm:7.2f}                  {gm/pm:.2f}")
    print(f"         runs: glmark2 {', '.join(f'{v:.2f}' for v in g[m])}; llum {', '.join(f'{v:.2f}' for v in lp[m])}")
PY
