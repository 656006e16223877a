#!/usr/bin/env bash
# Builds volshadow with AddressSanitizer and UndefinedBehaviorSanitizer into build-sanitize/
# (-DVOLSHADOW_SANITIZE=address,undefined: any report stops the program and fails its test)
# and runs the unit and gpu tests under them; CI runs it after tools/test.sh. Extra arguments
# go to ctest instead of that selection, e.g. -L 'image|stability' for the rest of the suite.
# Leaks inside the Vulkan loader, lavapipe and the validation layer, which are not built with
# the sanitizers, are suppressed (tests/sanitizer/lsan.supp says which and why).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOLSHADOW_WERROR=ON \
  -DVOLSHADOW_SANITIZE=address,undefined
cmake --build build-sanitize -j"$(nproc)"
if [ $# -eq 0 ]; then
  # `-L gpu` alone would match the image and stability tests too (they carry the label gpu).
  set -- -L 'unit|gpu' -LE 'image|stability'
fi
ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" "$@"
