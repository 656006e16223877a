#!/usr/bin/env bash
# Sets up a Debian 12 machine (missing packages only), builds volshadow and renders the
# built-in default scene to out/default.png (and the linear image to out/default.exr) with
# render's defaults: the min-max method at --quality balanced. Flags go on to render, e.g.
# tools/demo.sh --method raymarch --quality high.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$(nproc)" --target volshadow
mkdir -p out
build/tools/volshadow/volshadow render -o out/default.png "$@"
build/tools/volshadow/volshadow render -o out/default.exr "$@"
echo "wrote out/default.png and out/default.exr"
