#!/usr/bin/env bash
# Installs the Debian 12 packages volshadow needs (this is the only place the package list
# lives), then the npm packages of tools/gltf-validator. It installs only what is missing,
# so running it again is cheap.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  glslang-tools glslang-dev spirv-tools spirv-headers
  mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers vulkan-tools
  libglfw3-dev libimgui-dev libglm-dev libtinygltf-dev libstb-dev nlohmann-json3-dev
  libopenimageio-dev openimageio-tools
  libeigen3-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang clang-tidy clang-format graphviz
  xvfb xauth xdotool
  python3-matplotlib
  nodejs npm
)

# A package also counts as present when an installed package provides it: NodeSource's
# nodejs, for one, provides npm and conflicts with Debian's, and asking apt for npm then
# would replace that node.
provided=$(dpkg-query -W -f='${db:Status-Abbrev}|${Provides}\n' 2>/dev/null |
  awk -F'|' '$1 ~ /^ii/ { print $2 }' | tr ',' '\n' | sed -E 's/\(.*\)//; s/^ +//; s/ +$//')

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" &&
    ! grep -qxF "$p" <<<"$provided"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
else
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The Khronos glTF validator (test scenes.gltf_validator), pinned by its package-lock.json.
# npm ci recreates node_modules, so it runs again only when the lock file is newer.
validator_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/gltf-validator"
if [ ! -d "$validator_dir/node_modules" ] ||
  [ "$validator_dir/package-lock.json" -nt "$validator_dir/node_modules" ]; then
  echo "setup: installing the glTF validator into tools/gltf-validator/node_modules"
  npm ci --prefix "$validator_dir" --no-audit --no-fund
else
  echo "setup: glTF validator present"
fi
