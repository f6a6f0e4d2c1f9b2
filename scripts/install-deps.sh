#!/usr/bin/env bash
# Installs every build and test dependency of vkphong on Debian 12 (run as root).
# Idempotent: apt-get skips what is already installed. Why each package is here:
# docs/dependencies.md.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev vulkan-tools mesa-vulkan-drivers vulkan-validationlayers
  glslang-tools glslang-dev spirv-tools
  libglm-dev libglfw3-dev nlohmann-json3-dev libcli11-dev libstb-dev
  libpng-dev libimgui-dev libtinyobjloader-dev libtinygltf-dev libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev
  xvfb xauth xdotool
  assimp-utils
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "install-deps: all ${#packages[@]} packages present"
