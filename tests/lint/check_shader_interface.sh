#!/usr/bin/env bash
# No binding number or uniform field is typed in two languages (issue 10). The GLSL is the one
# place of both: C++ writes descriptors by the names the GLSL gives them (vk::ShaderWrites,
# the bindings reflected from the SPIR-V), and every uniform or push-constant block is a field
# list defined once in a *.glsl.h header that C++ expands into its struct
# (shaders/common/fields.glsl, engine/vk/std140_fields.hpp). This lint fails on
#   - a uniform or push-constant block in shaders/ whose body is not one field list;
#   - C++ in engine/ or tools/ that types a binding: vk::DescriptorWrites (by number),
#     `.bindings =` or vk::Binding (a hand-made layout), outside engine/vk which defines them;
#   - a C++ struct named like a GLSL block that does not expand the block's field list.
# Usage: check_shader_interface.sh SOURCE_DIR
set -euo pipefail
cd "$1"

# Nothing is exempt (the pattern matches no file); kept for a change in progress.
exempt='^(__none__)'

status=0

# 1. GLSL blocks: `uniform Name {`, then one line `VS_LIST(VS_FIELD, VS_FIELD_ARRAY)` (or the
#    min-max block's older `VS_MINMAX_UNIFORMS`), then `}`.
blocks=()
while IFS= read -r -d '' file; do
    [[ "$file" =~ $exempt ]] && continue
    while IFS=: read -r line name; do
        blocks+=("$name")
        body=$(sed -n "$((line + 1))p" "$file")
        close=$(sed -n "$((line + 2))p" "$file")
        if ! [[ "$body" =~ ^[[:space:]]*VS_[A-Z0-9_]+(\(VS_FIELD,\ VS_FIELD_ARRAY\))?[[:space:]]*$ ]] ||
            ! [[ "$close" =~ ^\} ]]; then
            echo "$file:$line: block $name: its body must be one field list (a *.glsl.h" \
                "header's LIST(VS_FIELD, VS_FIELD_ARRAY), shaders/common/fields.glsl)"
            status=1
        fi
    done < <(grep -nE '^\s*layout\(.*\)\s*uniform\s+[A-Za-z_][A-Za-z0-9_]*\s*\{' "$file" |
             sed -E 's/^([0-9]+):.*uniform\s+([A-Za-z_][A-Za-z0-9_]*).*/\1:\2/')
done < <(find shaders -type f -name '*.glsl' -printf '%p\0' | sort -z)

# 2. Hand-typed bindings in C++.
while IFS= read -r -d '' file; do
    [[ "$file" =~ $exempt ]] && continue
    [[ "$file" == engine/vk/* ]] && continue
    if grep -nE 'DescriptorWrites|\.bindings\s*=|vk::Binding\b' "$file" >/dev/null; then
        grep -nE 'DescriptorWrites|\.bindings\s*=|vk::Binding\b' "$file" |
            sed "s|^|$file:|; s|$|  <- a binding typed in C++; write by the GLSL's name (vk::ShaderWrites)|"
        status=1
    fi
done < <(find engine tools -type f \( -name '*.cpp' -o -name '*.hpp' \) -printf '%p\0' | sort -z)

# 3. A C++ struct named like a GLSL block, in a file that records draws or dispatches (it
#    includes vk/pipeline.hpp), mirrors the block unless it expands the field list.
for name in $(printf '%s\n' "${blocks[@]}" | sort -u); do
    while IFS=: read -r file line; do
        [[ "$file" =~ $exempt ]] && continue
        grep -q '#include "vk/pipeline.hpp"' "$file" || continue
        if ! sed -n "$((line + 1))p" "$file" | grep -q 'VS_STD140_FIELDS('; then
            echo "$file:$line: struct $name mirrors the GLSL block $name; expand its field list" \
                "(VS_STD140_FIELDS, engine/vk/std140_fields.hpp)"
            status=1
        fi
    done < <(grep -rnE "^\s*struct\s+$name\s*\{" engine tools --include=*.cpp --include=*.hpp |
             cut -d: -f1,2)
done

if [ "$status" -eq 0 ]; then
    echo "shader interface: every block is one field list, every binding written by name"
fi
exit "$status"
