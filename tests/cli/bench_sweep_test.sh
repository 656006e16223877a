#!/usr/bin/env bash
# `volshadow-bench sweep` as a user meets it: bad input refused with a message naming it (exit
# 1), the plan it lists, and a small real sweep on a glTF file made for nothing of volshadow's
# (no camera, no light, no medium) whose CSV and JSON carry every point and which
# tools/plots/plot_fronts.py turns into a figure. Usage:
#   bench_sweep_test.sh VOLSHADOW_BENCH SOURCE_DIR WORK_DIR PYTHON
set -u
bin=$1
src=$2
work=$3
python=$4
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

expect "unknown scene named" 1 "sweep: nope: neither a shipped scene" -- "$bin" sweep nope --list
expect "missing glTF file named" 1 "sweep: $work/none\.gltf: neither" -- "$bin" sweep "$work/none.gltf" --list
expect "unknown knob named" 1 "--knob foo=1: unknown knob 'foo'" -- "$bin" sweep colonnade --knob foo=1 --list
expect "knob value out of range names knob and field" 1 "--knob slices=5000: minmax\.slices = 5000" -- "$bin" sweep colonnade --knob slices=5000 --list
expect "knob value not a number" 1 "--knob steps: many: not a number" -- "$bin" sweep colonnade --knob steps=many --list
expect "fractional count refused" 1 "--knob terms: 1\.5: must be a whole number" -- "$bin" sweep colonnade --knob terms=1.5 --list
expect "bad path named" 1 "--knob path: sideways" -- "$bin" sweep colonnade --knob path=fragment,sideways --list
expect "unknown method named" 1 "--methods foo: not a swept method" -- "$bin" sweep colonnade --methods foo --list
expect "bad size named" 1 "--size 0x4" -- "$bin" sweep colonnade --size 0x4 --list
expect "a scene after --knob is a scene" 0 "^colonnade: " -- "$bin" sweep --knob steps=8 colonnade --list

# The plan: the default point once (every list that holds it merged into it), each value of
# each list, nothing for knobs the scene cannot use.
ray=(--methods raymarch --no-grid --no-presets --knob steps=8,16,256 --knob shadow-size=512,1024 --knob path=fragment,compute)
expect "ray-march plan: default + 2 steps + 1 map + 1 path" 0 "^colonnade: 5 points$" -- "$bin" sweep colonnade "${ray[@]}" --list
expect "the default point merges its lists" 0 "raymarch default\+steps\+shadow-size\+path: " -- "$bin" sweep colonnade "${ray[@]}" --list
expect "no shadow-map knob without geometry" 0 "^unshadowed: 4 points$" -- "$bin" sweep unshadowed "${ray[@]}" --list
expect "the joint grid multiplies its lists: 3 x 2 x 2, the default among them" 0 "^colonnade: 12 points$" -- "$bin" sweep colonnade --methods raymarch --no-presets --knob steps=256 --knob shadow-size=1024 --knob path=fragment --knob grid.steps=8,16,256 --knob grid.raymarch-shadow-size=512,1024 --knob grid.path=fragment,compute --list
expect "presets only: three a method" 0 "^colonnade: 6 points$" -- "$bin" sweep colonnade --methods minmax,raymarch --presets-only --list
expect "a directional light has no SVD knobs" 0 "^canopy: 1 points$" -- "$bin" sweep canopy --methods minmax --no-grid --no-presets --knob slices=1024 --knob columns=1024 --knob terms=2,3 --knob svd-grid=32 --knob epipole-angle=0.02 --knob sample-spacing=0 --knob shadow-size=1024 --list
the_defaults=(--methods minmax --no-grid --no-presets --knob slices=1024 --knob columns=1024 --knob terms=4 --knob svd-grid=0 --knob epipole-angle=0.02 --knob shadow-size=1024 --knob sample-spacing=2,4)
expect "epipolar sampling: a point a spacing where shadows are walked" 0 "^colonnade: 3 points$" -- "$bin" sweep colonnade "${the_defaults[@]}" --list
expect "the spacing's point says its spacing" 0 "minmax sample-spacing: .* spacing 4$" -- "$bin" sweep colonnade "${the_defaults[@]}" --list
expect "no spacing points without shadows (no walk)" 0 "^unshadowed: 1 points$" -- "$bin" sweep unshadowed "${the_defaults[@]}" --list

# A real sweep, small: a bare model gets a light and a fog, every point is measured.
box="$src/tests/data/scenes/box_on_plane.gltf"
small=(--size 32x32 --error-size 16x16 --frames 1 --no-grid --no-presets
    --knob slices=64 --knob columns=64 --knob terms=2 --knob svd-grid=32 --knob epipole-angle=0.02
    --knob sample-spacing=0
    --knob shadow-size=256 --knob steps=8,32 --knob path=compute
    --knob incremental.slices=64 --knob incremental.columns=1024 --knob incremental.terms=4)
expect "a sweep of a bare glTF model" 0 "box_on_plane: 13 points in" -- "$bin" sweep "$box" "${small[@]}" --out "$work/out"
expect "the sweep says what it added" 0 "no medium: the sweep adds a fog" -- cat "$work/out/box_on_plane.json"
checks=$((checks + 1))
if "$python" - "$work/out/box_on_plane.csv" "$work/out/box_on_plane.json" <<'PY'
import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
doc = json.load(open(sys.argv[2]))
assert len(rows) == 13 == len(doc["points"]), (len(rows), len(doc["points"]))
assert {r["method"] for r in rows} == {"minmax", "raymarch", "incremental"}
for r in rows:
    for key in ("error_same_map", "error_exact", "frame_ms", "scatter_ms"):
        v = float(r[key])
        assert math.isfinite(v) and v >= 0.0, (key, r)
    assert float(r["frame_ms"]) > 0.0, r
# More ray-march steps, less error (8 against 32 on the same map).
march = {int(r["steps"]): float(r["error_same_map"]) for r in rows
         if r["method"] == "raymarch" and r["path"] == "fragment" and r["shadow_size"] == "1024"}
assert march[32] < march[8], march
assert all(p["settings"]["path"] == "fragment" for p in doc["points"] if p["method"] == "minmax")
PY
then echo "ok   CSV and JSON hold every point, finite, and the steps lower the error"
else echo "FAIL CSV/JSON content"; failures=$((failures + 1)); fi

if "$python" -c "import matplotlib" 2>/dev/null; then
    expect "plot_fronts.py draws the sweep" 0 "wrote .*accuracy-box_on_plane\.png" -- "$python" "$src/tools/plots/plot_fronts.py" "$work/out" --images "$work/images"
    checks=$((checks + 1))
    [ -s "$work/images/accuracy-box_on_plane.png" ] && echo "ok   PNG written" || { echo "FAIL no PNG"; failures=$((failures + 1)); }
else
    echo "skip plot_fronts.py: $python has no matplotlib (tools/setup.sh installs python3-matplotlib)"
fi

echo "$(( checks - failures )) passed, $failures failed"
[ "$failures" -eq 0 ]
