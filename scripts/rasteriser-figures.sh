#!/bin/sh
# Renders the figures of docs/rasteriser.md with llum itself.
#   scripts/rasteriser-figures.sh [BUILD_DIR]     (default: build)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
llum=${1:-$root/build}/llum
out=$root/docs/images
scenes=$root/docs/scenes
mkdir -p "$out"
# Gouraud vs Phong under a close light (the lecture's "com es veu / com s'hauria de veure").
"$llum" render "$scenes/close-light.json" -o "$out/rast-gouraud.png" --shading gouraud
"$llum" render "$scenes/close-light.json" -o "$out/rast-phong.png" --shading phong
# Affine (the lecture's screen-space C_a, C_b, C_s) vs perspective-correct, on a receding floor
# of two triangles lit near its far corner, on the CPU renderer; then their difference.
"$llum" render "$scenes/floor.json" -o "$out/rast-affine.png" --backend cpu --interpolation affine
"$llum" render "$scenes/floor.json" -o "$out/rast-perspective.png" --backend cpu
"$llum" compare "$out/rast-affine.png" "$out/rast-perspective.png" --diff "$out/rast-affine-diff.png" || true
# The GPU draws the perspective-correct one.
"$llum" render "$scenes/floor.json" -o "$out/rast-perspective-gl.png" --reference "$out/rast-perspective.png"
rm -f "$out/rast-perspective-gl.png"
