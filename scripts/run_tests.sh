#!/usr/bin/env bash
# The test command: bash scripts/run_tests.sh
#
# On a fresh Debian machine: installs the packages the tests need (only the missing ones), configures
# and builds everything (library tests, examples, tools, benchmark programs, the Python module) into
# build/, and runs the whole CTest suite. Environment: NONLOCAL_BUILD_DIR (default build), JOBS
# (default 2). The Python module is built for Debian's python3, which has the Debian packages above
# (not for another python3 that may come first on PATH).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${NONLOCAL_BUILD_DIR:-$ROOT/build}
JOBS=${JOBS:-2}

PACKAGES=(g++ ninja-build cmake libcgal-dev libcgal-demo libeigen3-dev libtbb-dev libboost-dev libboost-program-options-dev
          python3 python3-numpy python3-matplotlib python3-dev pybind11-dev python3-pytest python3-distributed
          python3-setuptools python3-wheel python3-pip python3-venv python3-build python3-open3d python3-tqdm)
bash "$ROOT/scripts/install_packages.sh" "${PACKAGES[@]}"

start=$(date +%s)
# Ninja: one graph of every compile and link, both cores busy to the end, and no make process per
# target; the objects of a target compile before the libraries it links are built. A build
# directory made earlier keeps its generator.
GENERATOR=(-G Ninja)
[ -f "$BUILD/CMakeCache.txt" ] && GENERATOR=()
cmake -S "$ROOT" -B "$BUILD" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=Release -DNONLOCAL_BUILD_TESTS=ON \
  -DNONLOCAL_BUILD_EXAMPLES=ON -DNONLOCAL_BUILD_TOOLS=ON -DNONLOCAL_BUILD_BENCHMARKS=ON \
  -DNONLOCAL_BUILD_PYTHON=ON -DPython_EXECUTABLE=/usr/bin/python3
echo "configure done after $(( $(date +%s) - start )) s"
cmake --build "$BUILD" -j "$JOBS"
echo "build done after $(( $(date +%s) - start )) s"
cd "$BUILD"
status=0
ctest --output-on-failure --timeout 900 -j "$JOBS" || status=$?
echo "tests done after $(( $(date +%s) - start )) s"
exit $status
