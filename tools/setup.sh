#!/usr/bin/env bash
# hudsim set-up: installs the Debian packages that are missing, configures (Release) and builds.
#   tools/setup.sh          install + configure + build
#   tools/setup.sh --run    ... then run the main job (build/bin/hudsim, default scenario, headless)
#   tools/setup.sh --test   ... then run every test through ctest, then build the fuzz targets
#                           (build-fuzz/, clang-14, ASan + UBSan) and run each for 60 s (ctest -L fuzz)
#   HUDSIM_PEERS=1 tools/setup.sh   also installs MuJoCo/qhull/Simbody and configures -DHUDSIM_PEERS=ON
#   HUDSIM_SLURM=1 tools/setup.sh   also installs Slurm and munge (hudsim batch --backend slurm; the batch.slurm test)
# Idempotent and silent when nothing is missing. Nothing is downloaded at build time.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${HUDSIM_BUILD_DIR:-$root/build}"
mode="${1:-}"
case "$mode" in
  ""|--run|--test) ;;
  -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "setup.sh: unknown option '$mode' (expected --run or --test)" >&2; exit 2 ;;
esac

# The Debian 12 packages of DESIGN.md section 3 (plus spdlog/fmt for logging, nlohmann-json for
# hudlint's language server, clang for the fuzzer).
# The scene view: OpenGL through libepoxy, headless through EGL on Mesa (llvmpipe); libepoxy loads
# libGL.so.1 even for EGL, so libgl1 and Mesa's drivers (libgl1-mesa-dri) are named explicitly.
# The play window's tests run under Xvfb (xvfb-run needs xauth).
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libode-dev libassimp-dev libopencv-dev libopencv-contrib-dev
  libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev libsdl2-dev libsqlite3-dev fonts-dejavu-core
  libepoxy-dev libegl-dev libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri
  xvfb xauth
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev
)
# The optional peer benchmark (build/bin/hudsim_peers): HUDSIM_PEERS=1 tools/setup.sh
peers_flag=()
if [ "${HUDSIM_PEERS:-0}" = 1 ]; then
  packages+=(libmujoco-dev libqhull-dev libsimbody-dev)
  peers_flag=(-DHUDSIM_PEERS=ON)
fi
# The optional Slurm backend of `hudsim batch` (its test starts a one-node Slurm itself): HUDSIM_SLURM=1
if [ "${HUDSIM_SLURM:-0}" = 1 ]; then
  packages+=(slurm-wlm munge)
fi
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

jobs="$(nproc 2>/dev/null || echo 2)"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "${peers_flag[@]}" >/dev/null
fi
cmake --build "$build" --parallel "$jobs"

case "$mode" in
  --run) exec "$build/bin/hudsim" ;;
  --test)
    status=0
    (cd "$build" && ctest --no-tests=error --output-on-failure --parallel "$jobs" --timeout 600) || status=$?
    # The libFuzzer targets (tests/fuzz/): a build directory of their own that holds only them.
    fuzz="${HUDSIM_FUZZ_BUILD_DIR:-$root/build-fuzz}"
    if [ ! -f "$fuzz/CMakeCache.txt" ]; then
      cmake -S "$root" -B "$fuzz" -DHUDSIM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Release >/dev/null
    fi
    cmake --build "$fuzz" --parallel "$jobs"
    (cd "$fuzz" && ctest --no-tests=error --output-on-failure --parallel "$jobs" -L fuzz) || status=$?
    exit "$status"
    ;;
esac
