#!/usr/bin/env bash
# The docs/results.md table of incremental integration: per shipped scene and image size, the
# scatter AOV's relative L1 against the CPU reference on the same shadow map for incremental
# integration, min-max and the ray march (default settings), and the wall ms and CPU ms (all
# threads summed; of that, the near-epipole fallback's) of incremental integration itself
# (medians of 5 runs after a warm-up, no readback) beside the lavapipe frame ms of the other two (medians of 5 frames), all measured
# in one run.
# Usage: incremental_table.sh VOLSHADOW SCENES_DIR WORK_DIR [THREADS] [SIZES...]
set -eu
bin=$1
scenes=$2
work=$3
threads=${4:-2}
shift $(($# < 4 ? $# : 4))
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(128x96 512x384)
mkdir -p "$work"

error() {  # error IMAGE REFERENCE: relative L1 in percent
    "$bin" compare "$1" "$2" | awk '/^relative_l1/ { printf "%.3g%%", 100 * $2 }'
}
json() {  # json FILE EXPRESSION
    python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print('%.1f' % ($2))" "$1"
}

echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) CPUs, $threads threads"
echo
echo "| scene | size | incremental error | minmax error | raymarch error | incremental ms (wall / CPU / fallback CPU) | minmax frame ms | raymarch frame ms |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for size in "${sizes[@]}"; do
    for scene in colonnade window_room projector canopy unshadowed; do
        s="$scenes/$scene.gltf"
        w="$work/$scene-$size"
        common=(--size "$size" --aov scatter)
        "$bin" render "$s" "${common[@]}" --method reference -o "$w-ref.exr" 2>/dev/null
        for method in incremental minmax raymarch; do
            "$bin" render "$s" "${common[@]}" --method "$method" --threads "$threads" \
                --timings "$w-$method.json" --repeat 5 -o "$w-$method.exr" 2>/dev/null
        done
        echo "| $scene | $size | $(error "$w-incremental.exr" "$w-ref.exr") |" \
            "$(error "$w-minmax.exr" "$w-ref.exr") | $(error "$w-raymarch.exr" "$w-ref.exr") |" \
            "$(json "$w-incremental.json" "d['incremental']['wall_ms']") /" \
            "$(json "$w-incremental.json" "d['incremental']['cpu_ms']") /" \
            "$(json "$w-incremental.json" "d['incremental']['fallback_cpu_ms']") |" \
            "$(json "$w-minmax.json" "d['total_ms']") | $(json "$w-raymarch.json" "d['total_ms']") |"
    done
done
echo
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
