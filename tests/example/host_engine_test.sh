#!/usr/bin/env bash
# The example host engine as a user of the installed package meets it (issue 9, item 6):
# install the built volshadow to a fresh prefix, configure and build examples/host_engine
# against it as a separate project, check that it compiled against no header of volshadow's
# but the installed volshadow/ ones, run it through both ways in with validation on, and
# compare its scatter and transmittance with `volshadow render` of the same scene at the same
# settings.
#
# usage: host_engine_test.sh BUILD_DIR SOURCE_DIR VOLSHADOW_BINARY WORK_DIR CXX_COMPILER
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
volshadow=$3
work=$4
compiler=$5

rm -rf "$work"
mkdir -p "$work"
work=$(realpath "$work")
prefix="$work/prefix"
example="$work/build"

step() { printf '\n== %s\n' "$*"; }
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

step "install to $prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"

step "configure and build examples/host_engine against it"
start=$(date +%s)
cmake -S "$source/examples/host_engine" -B "$example" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DHOST_ENGINE_WERROR=ON >"$work/configure.log" ||
  { cat "$work/configure.log"; fail "the example does not configure against the package"; }
grep -q "volshadow_DIR:PATH=$prefix/" "$example/CMakeCache.txt" ||
  fail "find_package(volshadow) found a package outside $prefix"
cmake --build "$example" -j2 >"$work/build.log" ||
  { cat "$work/build.log"; fail "the example does not build against the package"; }
echo "example configured and built in $(($(date +%s) - start)) s"

# Every header the example's objects were compiled from: the system's, the installed
# volshadow/ ones, and the example's own (sources and generated SPIR-V). Nothing of
# volshadow's source or build tree.
ninja -C "$example" -t deps | awk '/^    /{print $1}' | sort -u >"$work/headers.txt"
outside=$(grep -v -e "^/usr/" -e "^$prefix/include/volshadow/" -e "^$source/examples/host_engine/" \
  -e "^$example/" "$work/headers.txt" || true)
[ -z "$outside" ] || fail "the example compiled against headers outside the package: $outside"
grep -q "^$prefix/include/volshadow/volshadow.hpp$" "$work/headers.txt" ||
  fail "the example did not read the installed volshadow/volshadow.hpp"

# One size and set of settings for both programs. Small: CI runs this on 2 cores.
settings=(--size 128x96 --shadow-size 256 --steps 64)
# The host runs the library's defaults; `volshadow render`'s balanced preset differs from them
# in its terms (the fewest below a 1e-4 residual, at most 8: window_room takes 8) and its
# epipolar sampling (every 4 pixels), so the render is given the library's 4 terms and a walk
# per pixel (render/quality.cpp).
library_defaults=(--terms 4 --sample-spacing 0)

# compare A REF BOUND WHAT: `volshadow compare`'s relative L1 must stay below BOUND, with
# no NaN/Inf on either side.
compare() {
  local out rel nonfinite
  out=$("$volshadow" compare "$1" "$2") || fail "$4: volshadow compare failed: $out"
  rel=$(awk '/^relative_l1/{print $2}' <<<"$out")
  nonfinite=$(awk '/^non_finite/{print $2 + $3}' <<<"$out")
  echo "$4: relative L1 $rel (bound $3), $(grep max_abs <<<"$out")"
  [ "$nonfinite" = 0 ] || fail "$4: $nonfinite NaN/Inf values"
  awk -v r="$rel" -v b="$3" 'BEGIN { exit !(r < b) }' || fail "$4: relative L1 $rel >= $3"
}

# Bounds on the relative L1 against `volshadow render`. The pictures differ by the host's
# conventions only: its D16 standard-Z shadow map (near plane at 1% of its range) resampled
# into volshadow's distance map, and its reversed-Z infinite-far D32 camera depth unprojected
# to distances, against volshadow's own distance maps. Measured at these settings, both
# scenes, both methods, both ways: scatter 1.55e-5 to 1.89e-5 (a few shadow-edge pixels),
# transmittance 4.1e-8 to 1.1e-7 (float rounding of the surface distances). Bounds 6e-5
# (3.2x the worst) and 5e-7 (4.5x). Broken on purpose, the scatter's relative L1 was 0.68
# with the camera projection handed over y-flipped, 1.3 to 1.8 with the shadow map's matrices
# y-flipped, and 0.31 with every frame put in frame slot 0 (the shown frame then read the
# next frame's camera).
declare -A bound=([scatter]=6e-5 [transmittance]=5e-7)
for scene in colonnade.gltf window_room.gltf; do
  for method in raymarch minmax; do
    step "$scene, $method"
    out="$work/$scene-$method"
    "$example/host_engine" "$source/scenes/$scene" "${settings[@]}" --method "$method" \
      --validate --out "$out" || fail "host_engine failed on $scene ($method)"
    for aov in scatter transmittance; do
      "$volshadow" render "$source/scenes/$scene" "${settings[@]}" "${library_defaults[@]}" \
        --method "$method" --aov "$aov" -o "$out/render-$aov.exr" >/dev/null
      for way in plan record; do
        compare "$out/$way-$aov.exr" "$out/render-$aov.exr" "${bound[$aov]}" \
          "$scene $method $way $aov"
      done
      # Both ways run the same passes on the same inputs: only the barriers differ.
      compare "$out/plan-$aov.exr" "$out/record-$aov.exr" 1e-30 "$scene $method plan vs record $aov"
    done
  done
done
echo "PASS"
