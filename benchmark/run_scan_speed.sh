#!/usr/bin/env bash
# The scan targets: the library's default call against CGAL::jet_smooth_point_set() with K = 100,
# measured in the same run on the same noisy fandisk samples (1% noise), one process per
# configuration so that each peak RSS is its own. Usage:
#   cmake --build BUILD_DIR --target nonlocal_speed_benchmark
#   benchmark/run_scan_speed.sh BUILD_DIR OUT_DIR [N ...]      (default N: 100000 1000000)
# Writes OUT_DIR/scan_speed.log and OUT_DIR/scan_speed.csv; the summary lines give the time ratio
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
python3 - "$OUT/scan_speed.csv" <<'PY' | tee -a "$OUT/scan_speed.log"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for n in sorted({int(r["n"]) for r in rows}):
    jet = [r for r in rows if int(r["n"]) == n and r["variant"] == "jet"]
    ours = [r for r in rows if int(r["n"]) == n and r["variant"] != "jet"]
    if not jet or not ours:
        continue
    j, o = jet[-1], ours[-1]
    per_point = (float(o["peak_rss_mb"]) - float(o["rss_before_mb"])) * 2**20 / n
    print(f"N={n}: default call (K={o['K']}, window={o['window']}, {o['iters']} iterations) "
          f"{float(o['seconds']):.2f} s, jet K={j['K']} {float(j['seconds']):.2f} s, "
          f"ratio {float(o['seconds']) / float(j['seconds']):.2f}; call memory {per_point:.0f} bytes per point")
PY
