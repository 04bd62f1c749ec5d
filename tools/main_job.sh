#!/usr/bin/env bash
# The main job: bash tools/main_job.sh [nonlocal_smooth options...]
#
# On a fresh Debian machine: installs the packages it needs (only the missing ones), configures and
# builds the three programs it uses into build/, samples CGAL's fandisk_large.off (a CAD part with
# sharp edges; Debian package libcgal-demo) into 20,000 points with 1% Gaussian noise (fixed seed),
# smooths them with nonlocal_smooth, and prints the quality figures of the noisy and the smoothed
# cloud against the clean shape. Files go to out/. Extra arguments are passed to nonlocal_smooth.
#
# Environment: NONLOCAL_BUILD_DIR (default build), NONLOCAL_OUT_DIR (default out), JOBS (default 2),
# NONLOCAL_POINTS (20000), NONLOCAL_NOISE (0.01), NONLOCAL_SEED (1).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${NONLOCAL_BUILD_DIR:-$ROOT/build}
OUT=${NONLOCAL_OUT_DIR:-$ROOT/out}
JOBS=${JOBS:-2}
POINTS=${NONLOCAL_POINTS:-20000}
NOISE=${NONLOCAL_NOISE:-0.01}
SEED=${NONLOCAL_SEED:-1}

step() { printf '\n== %s\n' "$*"; }

step "packages"
PACKAGES=(g++ make cmake libcgal-dev libcgal-demo libeigen3-dev libtbb-dev libboost-dev libboost-program-options-dev)
bash "$ROOT/scripts/install_packages.sh" "${PACKAGES[@]}"

step "build ($BUILD)"
mkdir -p "$BUILD"
# A new build directory gets only what the job needs; an existing one keeps its options.
OPTIONS=(-DNONLOCAL_BUILD_TOOLS=ON)
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  OPTIONS+=(-DCMAKE_BUILD_TYPE=Release -DNONLOCAL_BUILD_TESTS=OFF -DNONLOCAL_BUILD_EXAMPLES=OFF
            -DNONLOCAL_BUILD_BENCHMARKS=OFF -DNONLOCAL_BUILD_DEMO_PLUGIN=OFF)
fi
cmake -S "$ROOT" -B "$BUILD" "${OPTIONS[@]}" >"$BUILD/main_job_configure.log" 2>&1 ||
  { cat "$BUILD/main_job_configure.log"; echo "main_job: configuring failed" >&2; exit 1; }
cmake --build "$BUILD" --target nonlocal_smooth make_default_input evaluate_smoothing -j "$JOBS"

MESH="$BUILD/cgal_data/data/meshes/fandisk_large.off"
[ -f "$MESH" ] || { echo "main_job: $MESH missing (CGAL's data, package libcgal-demo)" >&2; exit 1; }
mkdir -p "$OUT"

step "default input: $POINTS points on fandisk_large.off, noise $NOISE of the bounding-box diagonal, seed $SEED"
"$BUILD/tools/make_default_input" "$MESH" "$OUT/fandisk" "$POINTS" "$NOISE" "$SEED"

step "nonlocal_smooth $OUT/fandisk_noisy.xyz $OUT/fandisk_smoothed.xyz --force $*"
"$BUILD/tools/nonlocal_smooth" "$OUT/fandisk_noisy.xyz" "$OUT/fandisk_smoothed.xyz" --force "$@"

step "quality against the clean shape"
"$BUILD/tools/evaluate_smoothing" "$OUT/fandisk_clean.xyz" "$OUT/fandisk_mesh.off" \
  "$OUT/fandisk_noisy.xyz" "$OUT/fandisk_smoothed.xyz"
echo
echo "files: $OUT/fandisk_{clean,noisy,smoothed}.xyz, $OUT/fandisk_mesh.off"
