#!/usr/bin/env bash
# The scan targets: the library's default call against CGAL::jet_smooth_point_set() with K = 100,
# measured in the same run on the same noisy fandisk samples (1% noise), one process per
# configuration so that each peak RSS is its own. Usage:
#   cmake --build BUILD_DIR --target nonlocal_speed_benchmark
#   benchmark/run_scan_speed.sh BUILD_DIR OUT_DIR [N ...]      (default N: 100000 1000000)
# Writes OUT_DIR/scan_speed.log, OUT_DIR/scan_speed.csv and the plot OUT_DIR/scan_speed.png
# (scan_speed_report.py, with Debian's python3-matplotlib); the summary lines give the time ratio
# (default call / jet) and the call's memory per point ((peak RSS - RSS before the call) / N).
set -euo pipefail
BUILD=${1:?build directory}
OUT=${2:?output directory}
shift 2
SIZES=("$@")
[ ${#SIZES[@]} -gt 0 ] || SIZES=(100000 1000000)
S=$BUILD/benchmark/nonlocal_speed_benchmark
mkdir -p "$OUT"
rm -f "$OUT/scan_speed.csv" "$OUT/scan_speed.log"
echo "machine: $(nproc) cores, load before the run: $(cut -d' ' -f1-3 /proc/loadavg)" | tee "$OUT/scan_speed.log"
for n in "${SIZES[@]}"; do
  "$S" --points "$n" --jet --csv "$OUT/scan_speed.csv" | tee -a "$OUT/scan_speed.log"
  "$S" --points "$n" --default-call --csv "$OUT/scan_speed.csv" | tee -a "$OUT/scan_speed.log"
done
/usr/bin/python3 "$(dirname "$0")/scan_speed_report.py" "$OUT/scan_speed.csv" "$OUT/scan_speed.png" \
  | tee -a "$OUT/scan_speed.log"
