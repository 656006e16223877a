#!/usr/bin/env bash
# Installs the Debian 12 packages volshadow needs. This is the only place the package
# list lives; it installs only what is missing, so running it again is cheap.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  glslang-tools glslang-dev spirv-tools spirv-headers
  mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers vulkan-tools
  libglfw3-dev libglm-dev libtinygltf-dev libstb-dev nlohmann-json3-dev
  libopenimageio-dev openimageio-tools
  libeigen3-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang clang-tidy clang-format graphviz
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
