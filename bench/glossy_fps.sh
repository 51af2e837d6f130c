#!/bin/sh
# Frames/s of the live pipeline with the glossy path on (the demo scene's materials lit by each
# frame's GGX prefilter, 128² faces) against diffuse-only (`--shading diffuse`), headless
# at 640×360 (supersampling 2, PNG output), on each renderer this machine has: llvmpipe through
# GL, lavapipe through Vulkan, and the CPU renderer (no adapter). The contenders alternate over
# ROUNDS rounds; each keeps its best time. The figure is the demo's own "in X s" (the loop
# over the frames: decode, light, prefilter, render, read back, tone-map, encode), the bake
# cached beforehand.
#   usage: bench/glossy_fps.sh [BIN] [FRAMES] [ROUNDS]     (BIN: a --profile test or release build)
set -eu
bin=${1:-target/debug/probelight}
frames=${2:-24}
rounds=${3:-2}
cache=$(mktemp -d)
out=$(mktemp -d)
trap 'rm -rf "$cache" "$out"' EXIT
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
WGPU_BACKEND=dx12 "$bin" demo --headless --frames 1 --cache-dir "$cache" -o "$out/warm" >/dev/null 2>&1
echo "uptime before: $(uptime)"
for r in $(seq "$rounds"); do
  for backend in gl vulkan dx12; do
    for shading in materials diffuse; do
      line=$(WGPU_BACKEND=$backend "$bin" demo --headless --frames "$frames" --size 640x360 --shading "$shading" \
        --cache-dir "$cache" -o "$out/$backend-$shading" 2>&1 | grep '^wrote')
      secs=$(echo "$line" | sed -E 's/.* in ([0-9.]+) s$/\1/')
      where=$(echo "$line" | sed -E 's/.*rendered on the ([A-Z]+)\).*/\1/')
      echo "round $r $backend($where) $shading $frames frames $secs s"
    done
  done
done
echo "uptime after: $(uptime)"
