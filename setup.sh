#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine (run as root):
#   bash setup.sh run    install what is needed, build, run the main job
#   bash setup.sh test   install what is needed, build, run the whole test suite
#   bash setup.sh build  install and build only
# Extra arguments after `run` go to the mission (`--world FILE`, `--realtime`, ...).
set -euo pipefail
cd "$(dirname "$0")"

# Debian packages the build and the tests need (docs/dependencies.md says why).
PACKAGES=(
  g++ cmake make ccache pkg-config git ca-certificates
  fastddsgen libfastrtps-dev libfastcdr-dev fastdds-tools
  libeigen3-dev libpcl-dev libopencv-dev libprotobuf-dev protobuf-compiler
  catch2 libyaml-cpp-dev libembree-dev libompl-dev
  cyclonedds-dev cyclonedds-tools
  libzstd-dev liblz4-dev libbz2-dev zlib1g-dev
  iproute2 procps
  openssl libssl-dev
)
# Only the test suite needs these: independent tools that read what our code
# writes or write what it reads (tcpdump captures the simulated OS1's UDP
# packets; ROS's own rosbag writes bags; Node.js runs the npm readers of MCAP
# pinned in tests/node/package-lock.json; Chromium shows the monitor's page to
# playwright-core).
TEST_PACKAGES=(tcpdump iproute2 curl python3 python3-rosbag python3-sensor-msgs python3-std-msgs nodejs chromium)
BUILD_DIR=${FLISP_BUILD_DIR:-build}
JOBS=$(nproc)

install_packages() {
  local missing=()
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q
    apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
}

# Debian's nodejs comes without npm (a separate package); NodeSource's includes it.
install_npm() {
  command -v npm >/dev/null || install_packages npm
}

build() {
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo
  cmake --build "$BUILD_DIR" -j"$JOBS"
}

case "${1:-}" in
  run)
    shift
    install_packages "${PACKAGES[@]}"
    build
    exec "$BUILD_DIR/apps/flisp" run config/missions/tunnel.yaml "$@"
    ;;
  test)
    install_packages "${PACKAGES[@]}" "${TEST_PACKAGES[@]}"
    install_npm
    npm ci --prefix tests/node --no-audit --no-fund --loglevel=error
    build
    cd "$BUILD_DIR"
    # Every test uses its own DDS domain id, so they run in parallel.
    ctest --output-on-failure -j"$JOBS" --timeout 900
    ;;
  build)
    install_packages "${PACKAGES[@]}"
    build
    ;;
  *)
    echo "usage: bash setup.sh run|test|build" >&2
    exit 2
    ;;
esac
