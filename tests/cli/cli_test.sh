#!/usr/bin/env bash
# The volshadow binary as a user meets it: exit codes, messages that name the problem, and
# no output file after a failure. Usage: cli_test.sh VOLSHADOW SOURCE_DIR WORK_DIR
set -u
bin=$1
src=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
failures=0
checks=0

expect() {  # expect NAME CODE PATTERN -- command...
    local name=$1 code=$2 pattern=$3
    checks=$((checks + 1))
    shift 4
    local out
    out=$("$@" 2>&1)
    local rc=$?
    if [ "$rc" -ne "$code" ]; then
        echo "FAIL $name: exit $rc, expected $code"; echo "$out" | tail -5; failures=$((failures + 1)); return
    fi
    if [ -n "$pattern" ] && ! grep -q -E -e "$pattern" <<<"$out"; then
        echo "FAIL $name: output lacks /$pattern/"; echo "$out" | tail -5; failures=$((failures + 1)); return
    fi
    echo "ok   $name"
}

no_file() {  # no_file NAME PATH
    checks=$((checks + 1))
    if [ -e "$2" ] || ls "$(dirname "$2")"/.*.tmp-* >/dev/null 2>&1; then
        echo "FAIL $1: $2 (or a temporary) exists after a failure"; failures=$((failures + 1))
    else
        echo "ok   $1"
    fi
}

expect "render default scene" 0 "" -- "$bin" render --method raymarch --validate --size 32x24 --steps 16 --shadow-size 64 -o "$work/ok.exr" --timings "$work/t.json"
checks=$((checks + 1))
[ -s "$work/ok.exr" ] && grep -q '"total_ms"' "$work/t.json" && echo "ok   outputs written" || { echo "FAIL outputs"; failures=$((failures + 1)); }
expect "render shipped scene as png" 0 "" -- "$bin" render "$src/scenes/window_room.gltf" --method raymarch --validate --size 24x16 --steps 8 --shadow-size 32 -o "$work/ok.png"
expect "missing scene" 1 "nope\.gltf" -- "$bin" render "$work/nope.gltf" -o "$work/missing.exr"
no_file "no output for a missing scene" "$work/missing.exr"
printf '{"asset": {"version": "2.0"}, "nodes": [{"children": [0]}], "scenes": [{"nodes": [0]}]}' > "$work/loop.gltf"
expect "node loop refused" 1 "loop\.gltf" -- "$bin" render "$work/loop.gltf" -o "$work/loop.exr"
no_file "no output for a node loop" "$work/loop.exr"
expect "unknown extension" 1 "\.tiff" -- "$bin" render -o "$work/out.tiff"
expect "unwritable directory" 1 "missing-dir" -- "$bin" render --method raymarch --size 8x8 --steps 4 --shadow-size 16 -o "$work/missing-dir/out.exr"
expect "bad size" 1 "--size" -- "$bin" render --size 0x10 -o "$work/bad.exr"
expect "bad g override" 1 "--g 1\.5: \|g\| must be < 1" -- "$bin" render --g 1.5 -o "$work/g.exr"
no_file "no output for a bad override" "$work/g.exr"
expect "minmax renders and reports its counts" 0 "hit the traversal bound" -- "$bin" render --validate --method minmax --size 32x24 --slices 64 --columns 64 -o "$work/mm.exr"
expect "minmax setting out of range" 1 "--slices" -- "$bin" render --method minmax --slices 5000 -o "$work/mm2.exr"
no_file "no output for a bad minmax setting" "$work/mm2.exr"
expect "incremental renders and reports its CPU time" 0 "ms on the CPU \(2 threads" -- "$bin" render --validate --method incremental --size 32x24 --slices 64 --columns 64 --threads 2 -o "$work/inc.exr"
checks=$((checks + 1))
[ -s "$work/inc.exr" ] && echo "ok   incremental output written" || { echo "FAIL incremental output"; failures=$((failures + 1)); }
expect "incremental refuses --threads 0" 1 "--threads 0" -- "$bin" render --method incremental --threads 0 -o "$work/inc0.exr"
no_file "no output for a bad --threads" "$work/inc0.exr"
expect "malformed flag" 2 "" -- "$bin" render --steps many -o "$work/x.exr"
expect "no subcommand" 2 "" -- "$bin"
expect "graph prints passes" 0 "raymarch" -- "$bin" graph --method raymarch --size 16x16
expect "graph --dot" 0 "digraph" -- "$bin" graph --dot --size 16x16
# The product's method and the balanced preset are the default (render/quality.hpp); a flag
# given explicitly wins over the preset, and the note on stderr leaves it out.
expect "graph defaults to min-max" 0 "minmax scatter" -- "$bin" graph --size 16x16
expect "--path compute switches every min-max pass" 0 'pass [0-9]+ "minmax tree" compute' -- "$bin" graph --path compute --size 16x16
expect "--pass-form overrides one pass" 0 'pass [0-9]+ "minmax scatter" compute' -- "$bin" graph --pass-form scatter=compute --size 16x16
expect "--pass-form keeps the rest fragment" 0 'pass [0-9]+ "minmax level 2" fragment' -- "$bin" graph --pass-form scatter=compute --size 16x16
expect "--pass-form names a pass with two forms" 1 "not a pass with two forms" -- "$bin" graph --pass-form camera=compute --size 16x16
expect "--pass-form takes fragment or compute" 1 "expected NAME=fragment or NAME=compute" -- "$bin" graph --pass-form tree=gpu --size 16x16
expect "the default is the balanced preset of minmax" 0 "--quality balanced \(minmax\): slices [0-9]+, columns" -- "$bin" graph --size 16x16
expect "--quality draft sets the ray march's steps" 0 "--quality draft \(raymarch\): steps [0-9]+, shadow map [0-9]+$" -- "$bin" graph --method raymarch --quality draft --size 16x16
expect "a flag given wins over the preset" 0 "--quality high \(raymarch\): shadow map [0-9]+$" -- "$bin" graph --method raymarch --quality high --steps 16 --size 16x16
expect "--quality takes only the three presets" 2 "" -- "$bin" graph --quality ultra --size 16x16
# A directional light gets the preset's directional columns; --columns alone sets its columns
# too, and --directional-columns wins for it. The tree of C columns has levels 1 .. ceil(log2 C),
# level 1 written by rectify: ceil(log2 C) - 1 level passes.
expect_levels() {  # expect_levels NAME LEVELS -- command...
    local name=$1 levels=$2
    checks=$((checks + 1))
    shift 3
    local got
    got=$("$@" 2>&1 | grep -c -E '^pass [0-9]+ "minmax level [0-9]+"')
    if [ "$got" -ne "$levels" ]; then
        echo "FAIL $name: $got tree levels, expected $levels"; failures=$((failures + 1)); return
    fi
    echo "ok   $name"
}
canopy="$src/scenes/canopy.gltf"
expect_levels "a directional light gets the preset's 4095 directional columns" 11 -- "$bin" graph "$canopy" --size 16x16
expect_levels "--columns 200 alone sets a directional light's columns" 7 -- "$bin" graph "$canopy" --size 16x16 --columns 200
expect_levels "--directional-columns 600 wins for a directional light" 9 -- "$bin" graph "$canopy" --size 16x16 --columns 200 --directional-columns 600
expect_levels "--directional-columns leaves a point light's 1024 columns" 9 -- "$bin" graph "$src/scenes/window_room.gltf" --size 16x16 --directional-columns 3000
expect "--directional-columns above the texture limit is refused" 1 "--directional-columns 4096: not 0" -- "$bin" graph "$canopy" --size 16x16 --directional-columns 4096
expect "shaders pass the DX9 profile" 0 "raymarch/raymarch_2d.frag" -- "$bin" shaders

# Files as most glTF assets are (issue 13 item 5): no camera and no light, or several lights.
box="$src/tests/data/scenes/box_on_plane.gltf"
lights3="$src/tests/data/scenes/three_lights.gltf"
small=(--method raymarch --size 32x24 --steps 16 --shadow-size 64)
expect "no light: the refusal names --light" 1 "box_on_plane\.gltf: no light: .*--light point\|spot\|directional" -- "$bin" render "$box" "${small[@]}" -o "$work/nolight.exr"
no_file "no output without a light" "$work/nolight.exr"
expect "--light spot frames and lights a bare model" 0 "no camera: framing the bounds" -- "$bin" render "$box" --light spot --sigma-s 0.2,0.2,0.2 --aov scatter --validate "${small[@]}" -o "$work/box_scatter.exr"
expect "the same model without a medium" 0 "added a spot light" -- "$bin" render "$box" --light spot --aov scatter "${small[@]}" -o "$work/box_dark.exr"
checks=$((checks + 1))
if "$bin" compare "$work/box_scatter.exr" "$work/box_dark.exr" | awk '$1 == "max_abs" { found = 1; exit !($2 > 0) } END { if (!found) exit 1 }'; then
    echo "ok   --sigma-s on a bare model scatters light (in-scattering above zero)"
else
    echo "FAIL --sigma-s on a bare model: no in-scattering"; failures=$((failures + 1))
fi
expect "--light point and directional render too" 0 "added a directional light" -- "$bin" render "$box" --light directional --validate "${small[@]}" -o "$work/box_sun.png"
expect "--light-position places the added light" 0 "added a point light at 0,9,0" -- "$bin" graph "$box" --light point --light-position 0,9,0 --size 16x16
expect "several lights: the note names the light and the flag" 0 "3 lights; using light 1 \(nodes\[1\], point.*--light-index" -- "$bin" render "$lights3" --light-index 1 "${small[@]}" -o "$work/lights3.exr"
expect "--light-index out of range names the count" 1 "--light-index 3: out of range: .*three_lights\.gltf has 3 lights" -- "$bin" render "$lights3" --light-index 3 "${small[@]}" -o "$work/index.exr"
no_file "no output for a light index out of range" "$work/index.exr"
expect "--light takes only the three types" 2 "" -- "$bin" render "$box" --light area -o "$work/area.exr"

echo "$(( checks - failures )) passed, $failures failed"
[ "$failures" -eq 0 ]
