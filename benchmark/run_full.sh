#!/bin/sh
# One command for the whole benchmark: quality table (4 models x 3 noise levels, 50k points),
# time vs N, speed/memory of the core function, plots, into OUT_DIR/quality, OUT_DIR/scaling and
# OUT_DIR/speed. Usage:
#   benchmark/run_full.sh BUILD_DIR [OUT_DIR]      (default OUT_DIR: benchmark/results)
# BUILD_DIR must have been configured with the benchmarks on and built:
#   cmake --build BUILD_DIR --target nonlocal_quality_benchmark nonlocal_speed_benchmark
# Stages can be skipped with SKIP_QUALITY=1, SKIP_SCALING=1, SKIP_SPEED=1.
set -e
BUILD=${1:?usage: run_full.sh BUILD_DIR [OUT_DIR]}
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=${2:-$HERE/results}
Q=$BUILD/benchmark/nonlocal_quality_benchmark
S=$BUILD/benchmark/nonlocal_speed_benchmark
mkdir -p "$OUT"
# Wall time of each stage, so the run's cost is on record beside its results.
STAGES="$OUT/run_full.log"
echo "run_full.sh started $(date -u '+%Y-%m-%d %H:%M:%S UTC'), load average $(cut -d' ' -f1-3 /proc/loadavg)" > "$STAGES"
stage_start() { STAGE_T0=$(date +%s); }
stage_end() { echo "$1: $(( $(date +%s) - STAGE_T0 )) s" | tee -a "$STAGES"; }

if [ -z "$SKIP_QUALITY" ]; then
  stage_start
  mkdir -p "$OUT/quality"
  "$Q" --methods "$HERE/methods.txt" --n 50000 --noise 0.005,0.01,0.015 \
       --models fandisk_large,armadillo,bunny00,ChineseDragon-10kv \
       --save-clouds fandisk_large:0.01 --out "$OUT/quality" | tee "$OUT/quality/run.log"
  stage_end "quality (4 models x 3 noise levels, 50k points)"
fi
if [ -z "$SKIP_SCALING" ]; then
  stage_start
  mkdir -p "$OUT/scaling"
  "$Q" --methods "$HERE/methods_scaling.txt" --models fandisk_large --noise 0.01 \
       --n "${SCALING_N:-10000,25000,50000,100000,200000,1000000}" --out "$OUT/scaling" | tee "$OUT/scaling/run.log"
  stage_end "time vs N (fandisk_large, 1%)"
fi
if [ -z "$SKIP_SPEED" ]; then
  # The speed targets: 50k points, K = 100, theta giving ~1000-2000 similar patches per point
  # (theta 0.005: ~1450 with the paper's descriptor on fandisk 50k). theta and the cap are the
  # paper's variant's options; the improved variant has neither.
  THETA=${SPEED_THETA:-0.005}
  stage_start
  mkdir -p "$OUT/speed"
  rm -f "$OUT/speed/speed.csv" "$OUT/speed/speed.log"
  for variant in improved paper; do
    PAPER_ONLY=
    [ $variant = paper ] && PAPER_ONLY="--theta $THETA"
    for run in "" --sequential; do
      "$S" --variant $variant --points 50000 -k 100 $PAPER_ONLY $run --csv "$OUT/speed/speed.csv" | tee -a "$OUT/speed/speed.log"
    done
    [ $variant = paper ] && PAPER_ONLY="$PAPER_ONLY --max-similar 300"
    for n in ${SPEED_SCALING_N:-100000 300000 1000000}; do
      "$S" --variant $variant --points "$n" -k 100 $PAPER_ONLY --csv "$OUT/speed/speed.csv" | tee -a "$OUT/speed/speed.log"
    done
  done
  stage_end "speed of the core (both variants, 50k to 1M)"
fi
SCALING_ARG=
[ -f "$OUT/scaling/results.csv" ] && SCALING_ARG="--scaling $OUT/scaling"
if [ -f "$OUT/quality/results.csv" ]; then
  /usr/bin/python3 "$HERE/plot_results.py" "$OUT/quality" $SCALING_ARG --render fandisk_large:0.01
fi
echo "run_full.sh finished $(date -u '+%Y-%m-%d %H:%M:%S UTC'), load average $(cut -d' ' -f1-3 /proc/loadavg)" >> "$STAGES"
