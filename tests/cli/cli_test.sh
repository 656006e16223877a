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

expect "render default scene" 0 "" -- "$bin" render --validate --size 32x24 --steps 16 --shadow-size 64 -o "$work/ok.exr" --timings "$work/t.json"
checks=$((checks + 1))
[ -s "$work/ok.exr" ] && grep -q '"total_ms"' "$work/t.json" && echo "ok   outputs written" || { echo "FAIL outputs"; failures=$((failures + 1)); }
expect "render shipped scene as png" 0 "" -- "$bin" render "$src/scenes/window_room.gltf" --validate --size 24x16 --steps 8 --shadow-size 32 -o "$work/ok.png"
expect "missing scene" 1 "nope\.gltf" -- "$bin" render "$work/nope.gltf" -o "$work/missing.exr"
no_file "no output for a missing scene" "$work/missing.exr"
printf '{"asset": {"version": "2.0"}, "nodes": [{"children": [0]}], "scenes": [{"nodes": [0]}]}' > "$work/loop.gltf"
expect "node loop refused" 1 "loop\.gltf" -- "$bin" render "$work/loop.gltf" -o "$work/loop.exr"
no_file "no output for a node loop" "$work/loop.exr"
expect "unknown extension" 1 "\.tiff" -- "$bin" render -o "$work/out.tiff"
expect "unwritable directory" 1 "missing-dir" -- "$bin" render --size 8x8 --steps 4 --shadow-size 16 -o "$work/missing-dir/out.exr"
expect "bad size" 1 "--size" -- "$bin" render --size 0x10 -o "$work/bad.exr"
expect "bad g override" 1 "--g 1\.5: \|g\| must be < 1" -- "$bin" render --g 1.5 -o "$work/g.exr"
no_file "no output for a bad override" "$work/g.exr"
expect "minmax renders and reports its counts" 0 "hit the traversal bound" -- "$bin" render --validate --method minmax --size 32x24 --slices 64 --columns 64 -o "$work/mm.exr"
expect "minmax setting out of range" 1 "--slices" -- "$bin" render --method minmax --slices 5000 -o "$work/mm2.exr"
no_file "no output for a bad minmax setting" "$work/mm2.exr"
expect "malformed flag" 2 "" -- "$bin" render --steps many -o "$work/x.exr"
expect "no subcommand" 2 "" -- "$bin"
expect "graph prints passes" 0 "raymarch" -- "$bin" graph --size 16x16
expect "graph --dot" 0 "digraph" -- "$bin" graph --dot --size 16x16
expect "shaders pass the DX9 profile" 0 "raymarch/raymarch_2d.frag" -- "$bin" shaders

echo "$(( checks - failures )) passed, $failures failed"
[ "$failures" -eq 0 ]
