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
#
# The work per frame differs with the framing (llum fills the view with the model's bounding
# sphere): the shader invocations of one frame are printed for both, llum's from its driver
# query, glmark2's from Mesa's GALLIUM_HUD counters dumped to files (a short windowed run:
# the HUD is drawn, and counted, on swaps), where the driver is Mesa's.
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
for m in ("gouraud","phong"): print("llum", '"$run"', m, j["pipelined_frame_ms"][m], j["frame_ms"][m])
i=j.get("invocations")
if i: print("count llum", i["vertex"], i["fragment"])' >>"$results"
done
hud=$(mktemp -d)
median() { sort -n "$1" | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
trap 'rm -rf "$results" "$hud"' EXIT
GALLIUM_HUD_PERIOD=0.2 GALLIUM_HUD_DUMP_DIR="$hud" GALLIUM_HUD="vs-invocations,ps-invocations" \
  xvfb-run -a -s "-screen 0 1024x768x24" glmark2 -s 800x600 \
  -b "shading:shading=phong:model=bunny:duration=2" >/dev/null 2>&1 || true
if [ -s "$hud/ps_invocations" ] && [ -s "$hud/vs_invocations" ]; then # per frame, one value per period
  echo "count glmark2 $(median "$hud/vs_invocations") $(median "$hud/ps_invocations")" >>"$results"
fi
python3 - "$results" <<'PY'
import statistics, sys
g, lp, lf, count = {}, {}, {}, {}
for line in open(sys.argv[1]):
    f = line.split()
    if f[0] == "count":
        count[f[1]] = (int(float(f[2])), int(float(f[3])))
    elif f[0] == "glmark2" and len(f) > 3:
        g.setdefault(f[2], []).append(1000.0 / float(f[3]))
    elif f[0] == "llum":
        lp.setdefault(f[2], []).append(float(f[3]))
        lf.setdefault(f[2], []).append(float(f[4]))
print("mode     glmark2 ms (FPS)        llum back to back ms (FPS)   llum each finished ms   ratio llum/glmark2 FPS")
for m in ("gouraud", "phong"):
    gm, pm, fm = statistics.median(g[m]), statistics.median(lp[m]), statistics.median(lf[m])
    print(f"{m:8} {gm:7.2f} ({1000/gm:6.1f})        {pm:7.2f} ({1000/pm:6.1f})              {fm:7.2f}                  {gm/pm:.2f}")
    print(f"         runs: glmark2 {', '.join(f'{v:.2f}' for v in g[m])}; llum {', '.join(f'{v:.2f}' for v in lp[m])}")
if "glmark2" in count and "llum" in count:
    (gv, gf), (lv, lfr) = count["glmark2"], count["llum"]
    print(f"shader invocations per frame: vertex glmark2 {gv:,}, llum {lv:,}; "
          f"fragment glmark2 {gf:,}, llum {lfr:,} ({lfr / gf:.2f}x glmark2's)")
else:
    print("shader invocations: not counted (GALLIUM_HUD or the driver query gave nothing)")
PY
