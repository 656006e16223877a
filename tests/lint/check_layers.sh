#!/usr/bin/env bash
# The engine's layers depend only downwards (docs/architecture.md, "The layers"). Each
# `#include "layer/..."` in engine/<layer>/ must name the same layer or one below it; the
# public headers (engine/include/volshadow) include nothing of the engine.
# Usage: check_layers.sh SOURCE_DIR
set -euo pipefail
cd "$1/engine"

# Bottom to top. This list is the one definition of the order.
layers=(core image scene dx9 vk fg reference minmax passes effect render api)

declare -A rank
for i in "${!layers[@]}"; do rank[${layers[$i]}]=$i; done

status=0
while IFS= read -r -d '' file; do
    layer=${file%%/*}
    if [ "$layer" = include ]; then
        # Public headers: only other public headers and system/third-party headers.
        if grep -nE '^\s*#\s*include\s+"' "$file" | grep -vE '#\s*include\s+"volshadow/' >/dev/null; then
            grep -nE '^\s*#\s*include\s+"' "$file" | grep -vE '#\s*include\s+"volshadow/' |
                sed "s|^|engine/$file:|; s|$|  <- a public header includes an engine header|"
            status=1
        fi
        continue
    fi
    if [ -z "${rank[$layer]+x}" ]; then
        echo "engine/$file: folder '$layer' is not in the layer list of tests/lint/check_layers.sh"
        status=1
        continue
    fi
    while IFS=: read -r line dep; do
        [ -n "${rank[$dep]+x}" ] || continue  # volshadow/ public headers and generated files
        if [ "${rank[$dep]}" -gt "${rank[$layer]}" ]; then
            echo "engine/$file:$line: '$layer' includes '$dep/', a layer above it (order: ${layers[*]})"
            status=1
        fi
    done < <(grep -nE '^\s*#\s*include\s+"[a-z0-9_]+/' "$file" |
             sed -E 's/^([0-9]+):\s*#\s*include\s+"([a-z0-9_]+)\/.*/\1:\2/')
done < <(find . -type f \( -name '*.hpp' -o -name '*.cpp' \) -printf '%P\0' | sort -z)

if [ "$status" -eq 0 ]; then
    echo "layers: every engine include points down (${layers[*]})"
fi
exit "$status"
