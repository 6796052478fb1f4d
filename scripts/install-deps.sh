#!/usr/bin/env bash
# Installs every Debian package truelight needs to build, test and run. Idempotent: packages
# already present are skipped, and apt-get update runs only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  clang clang-format libclang-rt-14-dev
  libembree-dev embree-tools
  libglm-dev
  # OpenImageIO: the tests and scenes/tools/make_textures build with it; truelight itself does not
  # link it (its .deb does not depend on it)
  libopenimageio-dev openimageio-tools libopenexr-dev
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgles-dev mesa-utils
  libepoxy-dev libglfw3-dev libimgui-dev
  libtbb-dev libpng-dev libjpeg-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  glslang-tools xvfb xauth x11-apps
  help2man strace libxml2-utils
  python3-matplotlib python3-numpy python3-pil
  chromium fonts-dejavu-core
  libzip-dev libssl-dev zip
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
