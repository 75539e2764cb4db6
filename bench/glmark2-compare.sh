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
# The work per frame differs: glmark2's canvas culls back faces (glEnable(GL_CULL_FACE));
# SPEC §2 draws both sides, and llum's default pipeline leaves out only the back faces that
# cannot show (closed meshes seen from outside, GlRenderer::setExactCulling: the same bytes as
# both sides, docs/architecture.md). So llum is measured four ways: on its own framing of the
# model (`llum bench MODEL`, the default pipeline), the same with every triangle drawn both
# sides as the lecture's pipeline does (LLUM_BOTH_SIDES=1), on glmark2's view of it (a scene
# file written here, the default pipeline: SPEC's image of glmark2's scene, the figure the
# goal of issue 15 is about), and on glmark2's view with back faces culled as glmark2 does
# (the `cull_back_faces` extension, which is not SPEC's image). glmark2's view is:
# glmark2's camera (its shading scene: the model's bounding-box centre 2 + r in front of the
# eye, r half the box's diagonal, fovy 2 atan(r / (2 + r)), near 2, far 2 + 2r), its light
# (eye space (20, 20, 10), 0.8 white) and its material (kd blue, ks 1, n 100), at glmark2's
# first frame (glmark2 then turns the model about y). The shader invocations of one frame are
# printed for each, llum's from its driver query, glmark2's from Mesa's GALLIUM_HUD counters
# dumped to files (a short windowed run: the HUD is drawn, and counted, on swaps).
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
scene=$(mktemp --suffix=.json)
culled=$(mktemp --suffix=.json)
trap 'rm -f "$results" "$scene" "$culled"' EXIT
python3 - "$MODEL" "$scene" "$culled" <<'PY'
import json, math, sys
lo, hi = [math.inf] * 3, [-math.inf] * 3
for line in open(sys.argv[1]):
    if line.startswith("v "):
        p = [float(x) for x in line.split()[1:4]]
        lo, hi = [min(a, b) for a, b in zip(lo, p)], [max(a, b) for a, b in zip(hi, p)]
c = [(a + b) / 2 for a, b in zip(lo, hi)]
r = math.dist(lo, hi) / 2
scene = {
    "camera": {"eye": [c[0], c[1], c[2] + 2 + r], "target": c, "up": [0, 1, 0],
               "fovy": math.degrees(2 * math.atan(r / (2 + r))), "near": 2, "far": 2 + 2 * r},
    "ambient": [0.1, 0.1, 0.1],
    "lights": [{"position": [20, 20, 10], "color": [0.8, 0.8, 0.8], "space": "eye"}],
    "objects": [{"mesh": sys.argv[1],
                 "material": {"ambient": [0.2, 0.2, 0.2], "diffuse": [0, 0, 1], "specular": [1, 1, 1],
                              "shininess": 100}}],
    "image": {"width": 800, "height": 600}}
json.dump(scene, open(sys.argv[2], "w"))
scene["cull_back_faces"] = True
json.dump(scene, open(sys.argv[3], "w"))
PY
for run in $(seq "$RUNS"); do
  for mode in gouraud phong; do
    echo "glmark2 $run $mode $(glmark_fps "$mode")" >>"$results"
  done
  for what in llum:"$MODEL" llum-both-sides:"$MODEL" llum-glmark2-view:"$scene" \
    llum-glmark2-view-culled:"$culled"; do
    cull=()
    [ "${what%%:*}" = llum-both-sides ] && cull=(LLUM_BOTH_SIDES=1)
    env "${cull[@]}" "$LLUM" bench "${what#*:}" --width 800 --height 600 --frames 60 --json |
      python3 -c 'import json,sys; j=json.load(sys.stdin); who="'"${what%%:*}"'"
for m in ("gouraud","phong"): print(who, '"$run"', m, j["pipelined_frame_ms"][m], j["frame_ms"][m])
i=j.get("invocations")
if i: print("count", who, i["vertex"], i["fragment"])' >>"$results"
  done
done
hud=$(mktemp -d)
median() { sort -n "$1" | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
trap 'rm -rf "$results" "$hud" "$scene" "$culled"' EXIT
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
    elif f[0].startswith("llum"):
        lp.setdefault((f[0], f[2]), []).append(float(f[3]))
        lf.setdefault((f[0], f[2]), []).append(float(f[4]))
WHO = ("llum", "llum-both-sides", "llum-glmark2-view", "llum-glmark2-view-culled")
names = {"llum": "llum, own framing", "llum-both-sides": "llum, all both sides",
         "llum-glmark2-view": "llum, glmark2's view",
         "llum-glmark2-view-culled": "llum, as glmark2 (cull)"}
print("mode     glmark2 ms (FPS)   llum                    back to back ms (FPS)  each finished ms  ratio llum/glmark2 FPS")
for m in ("gouraud", "phong"):
    gm = statistics.median(g[m])
    for who in WHO:
        pm, fm = statistics.median(lp[(who, m)]), statistics.median(lf[(who, m)])
        print(f"{m:8} {gm:7.2f} ({1000/gm:6.1f})   {names[who]:22}  {pm:7.2f} ({1000/pm:6.1f})       {fm:7.2f}           {gm/pm:.2f}")
    print(f"         runs: glmark2 {', '.join(f'{v:.2f}' for v in g[m])}; "
          + "; ".join(f"{who} {', '.join(f'{v:.2f}' for v in lp[(who, m)])}" for who in WHO))
for who in ("glmark2",) + WHO:
    if who in count:
        v, f = count[who]
        print(f"shader invocations per phong frame, {who}: vertex {v:,}, fragment {f:,}")
    else:
        print(f"shader invocations, {who}: not counted (GALLIUM_HUD or the driver query gave nothing)")
PY
