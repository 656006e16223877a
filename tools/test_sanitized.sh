#!/usr/bin/env bash
# Builds volshadow with AddressSanitizer and UndefinedBehaviorSanitizer into build-sanitize/
# (-DVOLSHADOW_SANITIZE=address,undefined: any report stops the program and fails its test)
# and runs the unit and gpu tests under them; CI runs it after tools/test.sh. Each gtest
# binary runs as one or a few ctests there (sanitized.NAME[.I], tests/CMakeLists.txt), the
# other tests as in the normal build. Extra arguments go to ctest instead of that selection,
# and then everything is built, e.g. -L 'image|stability' for the rest of the suite.
# Leaks inside lavapipe and the validation layer, which are not built with the sanitizers,
# are suppressed (tests/sanitizer/lsan.supp says which and why).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOLSHADOW_WERROR=ON \
  -DVOLSHADOW_SANITIZE=address,undefined
if [ $# -eq 0 ]; then
  # Only the programs that selection runs (about half of a full build's compile time).
  cmake --build build-sanitize -j"$(nproc)" --target volshadow_unit_gpu_test_programs
  # `-L gpu` alone would match the image and stability tests too (they carry the label gpu).
  set -- -L 'unit|gpu' -LE 'image|stability'
else
  cmake --build build-sanitize -j"$(nproc)"
fi
ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" "$@"
