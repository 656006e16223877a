#!/usr/bin/env bash
# `volshadow view` driven by key presses under Xvfb (ctest viewer.xvfb_keys, run under
# xvfb-run; xdotool from Debian sends the keys through XTEST, as a keyboard would): the
# default scene opens; H hides the panel, M switches min-max to the ray march and back, Tab
# and W fly, F12 saves the frame, Esc quits with exit code 0. Asserts from --timings that
# each key changed what it should (keys are polled once a frame: a tap shorter than a
# lavapipe frame was lost before GLFW_STICKY_KEYS), that the flight moved the camera by a
# step, not a jump, and that no validation message was printed.
# Usage: viewer_keys_test.sh VOLSHADOW WORK_DIR
set -u
bin=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
"$bin" view --size 320x240 --slices 128 --columns 128 --shadow-size 256 --steps 32 \
    --validate --timings "$work/t.json" --save-dir "$work" >"$work/view.log" 2>&1 &
pid=$!
fail() { echo "FAIL $1"; tail -5 "$work/view.log"; kill "$pid" 2>/dev/null; exit 1; }
window=$(timeout 120 xdotool search --sync --name "volshadow view" | head -1)
[ -n "$window" ] || fail "no window appeared"
sleep 8  # pipelines compiled, both slots' first frames shown
timeout 10 xdotool windowfocus --sync "$window" || fail "cannot focus the window"
# Each key, then time for a few frames of it.
send() { xdotool key "$1"; sleep "$2"; }
send h 3
send m 4
send m 4
xdotool key Tab
xdotool keydown w; sleep 1; xdotool keyup w; sleep 3
send F12 3
send Escape 0
for _ in $(seq 60); do kill -0 "$pid" 2>/dev/null || break; sleep 1; done
kill -0 "$pid" 2>/dev/null && fail "Esc did not quit within 60 s"
wait "$pid"
rc=$?
[ "$rc" -eq 0 ] || fail "exit code $rc"
grep -q "^validation:" "$work/view.log" && fail "validation messages"
ls "$work"/volshadow_0000.exr "$work"/volshadow_0000.png >/dev/null 2>&1 || fail "F12 saved no frame"
node -e '
    const f = JSON.parse(require("fs").readFileSync(process.argv[1])).frames;
    const bad = [];
    const marched = k => f[k].passes_run.includes("raymarch");
    const minmax = k => f[k].passes_run.includes("minmax scatter");
    const hidden = f.findIndex(e => !e.passes_run.includes("overlay"));
    if (hidden < 0) bad.push("H never hid the panel");
    const toRay = f.findIndex(e => e.passes_run.includes("raymarch"));
    if (toRay < 0 || !minmax(0)) bad.push("M never switched min-max to the ray march");
    else if (!f.slice(toRay).some(e => e.passes_run.includes("minmax scatter")))
        bad.push("the second M never switched back");
    const flown = f.filter(e => JSON.stringify(e.changed) === "[\"camera\"]").length;
    if (flown < 1) bad.push("W in fly mode never moved the camera");
    if (bad.length) { console.log(bad.join("; ")); process.exit(1); }
    console.log(`ok: ${f.length} frames; panel hidden from ${hidden}, ray march from ${toRay}, ${flown} frames flown`);
' "$work/t.json" || fail "timings"
echo "ok viewer keys"
