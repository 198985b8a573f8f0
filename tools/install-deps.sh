#!/usr/bin/env bash
# Installs the Debian 12 packages HyCAR builds and tests with. Idempotent: when every package is
# already there it only checks and returns, so the README commands stay quick on a ready machine.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libmrpt-dev libeigen3-dev libopencv-dev libbox2d-dev libassimp-dev
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  catch2 libdxflib-dev nlohmann-json3-dev libcli11-dev
  # The topology picture's room labels are UTF-8 ("Fællesrum"), which OpenCV's Hershey fonts
  # cannot draw: OpenCV's FreeType module and the font it draws them in (DejaVu Sans).
  libopencv-contrib-dev fonts-dejavu-core
  # The sharded-batch recipes and their tests: GNU parallel, and a single-node Slurm cluster
  # that the [slurm] test starts itself (no service is enabled or configured here).
  parallel slurmctld slurmd slurm-client
  # rawlog-edit, which the [rawlog] test runs on a run's rawlog.
  mrpt-apps
  # assimp's own test models: the [bounded] tests import its valid and invalid ones.
  assimp-testmodels
  # The 3-D scene's offscreen rendering (MRPT's CFBORender): an EGL vendor and Mesa's software
  # renderer, which --no-install-recommends would leave out of a machine without a GPU.
  libegl1 libegl-mesa0 libgl1-mesa-dri
  # OpenGL's link libraries and headers: the live window's test reads the window's pixels back.
  libgl-dev libegl-dev
  # The live window's tests (hycar run --view) on a virtual display: xvfb-run and its xauth.
  xvfb xauth
  # The sanitizer trees of CI (tools/ci-sanitizers.sh) and the fuzz targets: clang and its
  # sanitizer and libFuzzer runtimes, which --no-install-recommends would leave out.
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=()
if ((EUID != 0)); then
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
