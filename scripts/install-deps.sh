#!/usr/bin/env bash
# Installs every build and test dependency of vkphong on Debian 12 (run as root).
# Idempotent: apt-get skips what is already installed. Why each package is here:
# docs/dependencies.md.
#
#   scripts/install-deps.sh [--fuzz] [--model-bench] [--python-bench]
#
# Optional extras, for tools no default build or test uses:
#   --fuzz         clang with libFuzzer, for cmake --preset fuzz (scripts/fuzz-smoke.sh)
#   --model-bench  f3d and GNU time, for bench/model_bench.py (docs/performance.md)
#   --python-bench VTK's and moderngl's Python bindings, for bench/python_bench.py
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev vulkan-tools mesa-vulkan-drivers vulkan-validationlayers
  glslang-tools glslang-dev spirv-tools
  libglm-dev libglfw3-dev nlohmann-json3-dev libcli11-dev libstb-dev
  libpng-dev nettle-dev libimgui-dev libtinygltf-dev libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev
  libsimdjson-dev
  xvfb xauth xdotool
  assimp-utils assimp-testmodels
  slurm-wlm munge ffmpeg
  python3-dev pybind11-dev python3-numpy python3-pytest
)

for option in "$@"; do
  case $option in
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    --model-bench) packages+=(f3d time) ;;
    --python-bench) packages+=(python3-vtk9 python3-moderngl time) ;;
    *) echo "install-deps: unknown option $option (--fuzz, --model-bench, --python-bench)" >&2; exit 2 ;;
  esac
done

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
