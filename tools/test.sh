#!/usr/bin/env bash
# Sets up a Debian 12 machine (missing packages only), builds volshadow with warnings as
# errors, and runs every test: CPU unit tests and GPU tests on lavapipe with the validation
# layer and synchronization validation. Extra arguments go to ctest (e.g. -L gpu).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOLSHADOW_WERROR=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
