#!/usr/bin/env bash
# Every C++ file follows .clang-format. Usage: check_format.sh SOURCE_DIR
set -euo pipefail
cd "$1"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
else
    mapfile -t files < <(find engine tools tests -name '*.cpp' -o -name '*.hpp')
fi
if clang-format --dry-run -Werror "${files[@]}"; then
    echo "${#files[@]} passed, 0 failed"
else
    echo "clang-format: run 'clang-format -i' on the files above"
    exit 1
fi
