#!/usr/bin/env bash
# `volshadow view` under Xvfb on lavapipe with validation on (ctest viewer.xvfb_script, which
# runs this under xvfb-run): a scripted path on two shipped scenes with a resize in it.
# Asserts: zero validation messages; the swapchain frames (read back) equal the frames of
# `volshadow render --script` (the same path without a window) and agree with `volshadow
# render` at the same camera within the bounds below; the frame after the resize has the new
# size; a camera-only frame re-ran only view-dependent passes, and still frames neither
# recomputed nor (once each slot holds them) uploaded the SVD tables; without a display `view`
# exits 1 saying so. Usage: viewer_test.sh VOLSHADOW SOURCE_DIR WORK_DIR
set -u
bin=$1
src=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
failures=0
checks=0

fail() { echo "FAIL $1"; failures=$((failures + 1)); }
ok() { echo "ok   $1"; }
check() { checks=$((checks + 1)); }

# relative_l1 of `volshadow compare A B`, or "error".
rel_l1() { "$bin" compare "$1" "$2" 2>&1 | awk '/^relative_l1/ { print $2; found = 1 } END { if (!found) print "error" }'; }
max_abs() { "$bin" compare "$1" "$2" 2>&1 | awk '/^max_abs/ { print $2; found = 1 } END { if (!found) print "error" }'; }
# below VALUE BOUND: VALUE <= BOUND (numbers as compare prints them)
below() { awk -v v="$1" -v b="$2" 'BEGIN { exit !(v != "error" && v + 0 <= b + 0) }'; }

expect_below() {  # NAME VALUE BOUND
    check
    if below "$2" "$3"; then ok "$1 ($2 <= $3)"; else fail "$1: $2, bound $3"; fi
}

# Without a display: exit 1 and a message that says so.
check
out=$(env -u DISPLAY -u WAYLAND_DISPLAY "$bin" view --size 64x48 2>&1)
rc=$?
if [ "$rc" -eq 1 ] && grep -q "no display" <<<"$out"; then ok "no display: exit 1, says so"; else
    fail "no display: exit $rc"; echo "$out" | tail -3; fi

# One scene's run: SCENE METHOD A A_TARGET B B_TARGET EXTRA_FLAGS...
# Frames: 0 at camera A (128x96), 1 at B (the camera alone moved), 2 at B after a resize to
# 160x120, 3 and 4 with the overlay shown (Dear ImGui lays a new window out on its first frame
# and draws it from the second).
run_scene() {
    local name=$1 method=$2 a=$3 at=$4 b=$5 bt=$6
    shift 6
    local dir="$work/$name"
    mkdir -p "$dir"
    cat >"$dir/path.json" <<JSON
{"frames": 5,
 "keys": [{"frame": 0, "camera": {"position": [$a], "target": [$at]}, "size": [128, 96],
           "overlay": false},
          {"frame": 1, "camera": {"position": [$b], "target": [$bt]}},
          {"frame": 2, "size": [160, 120]},
          {"frame": 3, "overlay": true}]}
JSON
    local flags=(--method "$method" --validate "$@")
    check
    if "$bin" view "$src/scenes/$name.gltf" "${flags[@]}" --script "$dir/path.json" \
        --frames-out "$dir/view" --timings "$dir/view.json" >"$dir/view.log" 2>&1 &&
        ! grep -q "^validation:" "$dir/view.log"; then
        ok "$name: view --script ran 5 frames, no validation message"
    else
        fail "$name: view --script"; tail -5 "$dir/view.log"; return
    fi
    check
    if "$bin" render "$src/scenes/$name.gltf" "${flags[@]}" --script "$dir/path.json" \
        --frames-out "$dir/headless" >"$dir/headless.log" 2>&1; then
        ok "$name: render --script"
    else
        fail "$name: render --script"; tail -5 "$dir/headless.log"
    fi
    # The swapchain's frames are the offscreen path's to the code: one display pass, one
    # format of codes.
    for f in 0000 0001 0002; do
        expect_below "$name: frame $f, swapchain = render --script (max abs)" \
            "$(max_abs "$dir/view/frame_$f.png" "$dir/headless/frame_$f.png")" 0
    done
    # volshadow's own renderer at the same camera and size.
    "$bin" render "$src/scenes/$name.gltf" "${flags[@]}" --size 128x96 \
        --camera-position "$a" --camera-target "$at" -o "$dir/ref_a.png" >/dev/null 2>&1
    "$bin" render "$src/scenes/$name.gltf" "${flags[@]}" --size 128x96 \
        --camera-position "$a" --camera-target "$at" -o "$dir/ref_a.exr" >/dev/null 2>&1
    "$bin" render "$src/scenes/$name.gltf" "${flags[@]}" --size 160x120 \
        --camera-position "$b" --camera-target "$bt" -o "$dir/ref_b.png" >/dev/null 2>&1
    # Bounds: see docs/viewer.md, "How the viewer is tested" (measured, with headroom).
    expect_below "$name: frame 0 vs render (PNG codes, rel. L1)" \
        "$(rel_l1 "$dir/view/frame_0000.png" "$dir/ref_a.png")" "$PNG_L1"
    expect_below "$name: frame 0 vs render (PNG codes, max abs)" \
        "$(max_abs "$dir/view/frame_0000.png" "$dir/ref_a.png")" "$PNG_MAX"
    expect_below "$name: frame 0 vs render (linear EXR, rel. L1)" \
        "$(rel_l1 "$dir/view/frame_0000.exr" "$dir/ref_a.exr")" "$EXR_L1"
    expect_below "$name: frame 2 after the resize vs render at 160x120 (rel. L1)" \
        "$(rel_l1 "$dir/view/frame_0002.png" "$dir/ref_b.png")" "$PNG_L1"
    expect_below "$name: frame 2 after the resize vs render at 160x120 (max abs)" \
        "$(max_abs "$dir/view/frame_0002.png" "$dir/ref_b.png")" "$PNG_MAX"
    # The timings: a camera-only frame redid no shadow map, and the resize was seen.
    check
    if node -e '
        const t = JSON.parse(require("fs").readFileSync(process.argv[1]));
        const f = t.frames;
        const bad = [];
        if (f.length !== 5) bad.push(`${f.length} frames`);
        if (f[0].width !== 128 || f[0].height !== 96) bad.push(`frame 0 is ${f[0].width}x${f[0].height}`);
        if (f[2].width !== 160 || f[2].height !== 120) bad.push(`frame 2 is ${f[2].width}x${f[2].height}`);
        if (JSON.stringify(f[1].changed) !== "[\"camera\"]") bad.push(`frame 1 changed ${f[1].changed}`);
        if (!f[0].shadow_map_rendered) bad.push("frame 0 drew no shadow map");
        for (const k of [1, 2, 3, 4]) {
            if (f[k].shadow_map_rendered || f[k].passes_run.some(p => p.startsWith("shadow-map")))
                bad.push(`frame ${k} drew the shadow map: ${f[k].passes_run}`);
            if (!(f[k].gpu_ms > 0)) bad.push(`frame ${k} has no GPU time`);
        }
        // Frame 1 is slot 1'"'"'s first: its copy of the map is made once; slot 0 keeps its own.
        for (const k of [2, 3, 4]) {
            if (f[k].shadow_map_resampled || f[k].passes_run.some(p => p.startsWith("host shadow")))
                bad.push(`frame ${k} resampled the shadow map: ${f[k].passes_run}`);
        }
        if (!f[4].passes_run.includes("overlay")) bad.push("frame 4 drew no overlay");
        // Min-max: the SVD tables follow the camera and the size (frames 0, 1, 2); frames 3
        // and 4 stand still, so they come from the cache, and slot 0 (frame 4) already holds
        // frame 2'"'"'s: no upload pass; slot 1 (frame 3) holds frame 1'"'"'s: one upload.
        if (process.argv[2] === "minmax") {
            const up = k => f[k].passes_run.includes("upload svd tables");
            for (const k of [0, 1, 2])
                if (!f[k].tables_recomputed || !f[k].tables_uploaded || !up(k))
                    bad.push(`frame ${k} did not compute and upload its tables`);
            if (f[3].tables_recomputed || !f[3].tables_uploaded || !up(3))
                bad.push("frame 3 recomputed its tables or did not upload them to slot 1");
            if (f[4].tables_recomputed || f[4].tables_uploaded || up(4))
                bad.push(`frame 4 redid its tables: ${f[4].passes_run}`);
        }
        if (bad.length) { console.log(bad.join("; ")); process.exit(1); }' "$dir/view.json" "$method"; then
        ok "$name: timings: camera-only frames ran only view-dependent passes; resize seen; still frames kept the tables"
    else
        fail "$name: timings"
    fi
}

# Bounds (docs/viewer.md, "How the viewer is tested"). The PNGs were equal code for code
# (rel. L1 0): volshadow's camera rebuilt from float matrices may still move a value across a
# code boundary, so one code (1/255) anywhere and 1e-4 rel. L1. The linear EXRs differ by
# 1.5e-7 (colonnade) and 8.6e-8 (window room) rel. L1: 1e-6, 6x headroom.
PNG_L1=${PNG_L1:-1e-4}
PNG_MAX=${PNG_MAX:-0.0039216}
EXR_L1=${EXR_L1:-1e-6}

run_scene colonnade minmax "-1.5,1.7,9.5" "0.3,1.9,0" "1.5,2.2,9" "0.3,1.9,0" \
    --shadow-size 256 --slices 128 --columns 128
run_scene window_room raymarch "-1.2,1.5,3.3" "0,1.7,-4" "-0.6,1.4,3.1" "0,1.7,-4" \
    --shadow-size 128 --steps 48

echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
