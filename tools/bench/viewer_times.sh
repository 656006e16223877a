#!/usr/bin/env bash
# The docs/viewer.md table of frame times: `volshadow view` (run it under xvfb-run, or on a
# display) on a 40-frame sideways sweep of the camera, looking at the scene camera's target,
# with the panel shown, per scene, size and method. Reported from --timings: the median (and worst)
# CPU ms of a frame's work, the median GPU ms of its passes, the median interval between frames
# (so the frame rate), and how many frames redrew the shadow map and rebuilt the graph; the
# first 4 frames (pipelines compiled, graphs built for both slots) are left out of the medians.
# Usage: [METHODS="minmax raymarch"] viewer_times.sh VOLSHADOW SCENES_DIR WORK_DIR [SCENE...]
set -eu
bin=$1
scenes=$2
work=$3
shift 3
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(colonnade window_room)
mkdir -p "$work"
# Each scene's path: from, to (camera positions) and the target (scenes/README.md cameras).
declare -A from=([colonnade]="-3,1.7,9.2" [window_room]="-1.6,1.5,3.3" [canopy]="-7,2.6,6.5")
declare -A to=([colonnade]="0,1.7,9.6" [window_room]="-0.6,1.5,3.1" [canopy]="-4,2.6,8.2")
declare -A target=([colonnade]="0.3,1.9,0" [window_room]="0,1.7,-4" [canopy]="-0.4,2.7,-0.5")

echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) CPUs"
echo
echo "| scene | size | method | CPU ms median / worst | GPU ms median | frame interval ms median (fps) | shadow map drawn | graph rebuilt |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for name in "${names[@]}"; do
    for size in 512x512 1024x768; do
        w=${size%x*}
        h=${size#*x}
        # The camera sweeps sideways past the scene's own camera, looking at its target.
        path="$work/path_${name}_${size}.json"
        printf '{"frames": 40, "keys": [{"frame": 0, "size": [%s, %s], "camera": {"position": [%s], "target": [%s]}}, {"frame": 39, "camera": {"position": [%s], "target": [%s]}}]}\n' \
            "$w" "$h" "${from[$name]}" "${target[$name]}" "${to[$name]}" "${target[$name]}" >"$path"
        for method in ${METHODS:-minmax raymarch}; do
            out="$work/${name}_${size}_${method}"
            mkdir -p "$out"
            "$bin" view "$scenes/$name.gltf" --size "$size" --method "$method" \
                --script "$path" --timings "$out/t.json" \
                >"$out/log" 2>&1 || { echo "| $name | $size | $method | failed: $(tail -1 "$out/log") |"; continue; }
            node -e '
                const t = JSON.parse(require("fs").readFileSync(process.argv[1])).frames.slice(4);
                const med = a => { const s = [...a].sort((x, y) => x - y); return s[Math.floor(s.length / 2)]; };
                const cpu = t.map(f => f.cpu_ms), gpu = t.map(f => f.gpu_ms), gap = t.map(f => f.interval_ms);
                const all = JSON.parse(require("fs").readFileSync(process.argv[1])).frames;
                console.log(`| ${process.argv[2]} | ${process.argv[3]} | ${process.argv[4]} | ` +
                    `${med(cpu).toFixed(2)} / ${Math.max(...cpu).toFixed(2)} | ${med(gpu).toFixed(1)} | ` +
                    `${med(gap).toFixed(1)} (${(1000 / med(gap)).toFixed(1)}) | ` +
                    `${all.filter(f => f.shadow_map_rendered).length} of ${all.length} | ` +
                    `${all.filter(f => f.graph_rebuilt).length} of ${all.length} |`);' \
                "$out/t.json" "$name" "$size" "$method"
        done
    done
done
