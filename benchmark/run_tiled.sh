#!/usr/bin/env bash
# Clouds larger than memory: the tool's run in tiles on a noisy fandisk sample (1% noise), under a
# memory cap, timed by /usr/bin/time -v (peak RSS). Usage:
#   cmake --build BUILD_DIR --target nonlocal_smooth make_noisy_ply
#   benchmark/run_tiled.sh BUILD_DIR OUT_DIR [N [MIB]]      (default: 10000000 points, 1024 MiB)
# MESH overrides the model (default: CGAL's fandisk_large in the build's data).
# Writes OUT_DIR/tiled_N.log (the tool's summary and /usr/bin/time's report). The input and output
# clouds (about 24 bytes a point each) and the tool's scratch files (about 32 bytes a point read,
# halos included) go to OUT_DIR/scratch, removed at the end.
set -euo pipefail
BUILD=${1:?build directory}
OUT=${2:?output directory}
N=${3:-10000000}
MIB=${4:-1024}
MESH=${MESH:-$BUILD/cgal_data/data/meshes/fandisk_large.off}
mkdir -p "$OUT/scratch"
LOG=$OUT/tiled_$N.log
echo "machine: $(nproc) cores, load before the run: $(cut -d' ' -f1-3 /proc/loadavg)" | tee "$LOG"
"$BUILD/benchmark/make_noisy_ply" "$MESH" "$N" 0.01 1 "$OUT/scratch/input.ply"
/usr/bin/time -v "$BUILD/tools/nonlocal_smooth" "$OUT/scratch/input.ply" "$OUT/scratch/output.ply" --force \
  --max-memory "$MIB" 2>&1 | grep -v '^smoothing [0-9]*%$' | tee -a "$LOG"
rm -rf "$OUT/scratch"
