#!/bin/sh
# Regenerates doc/fig/fandisk_cross_section.png, the figure of the README and of the user manual,
# with this repository's own programs, and prints the figures its caption and the manual quote
# (the tool's summaries: K, similar patches or peers, stage times; the quality table).
#
#   doc/fig/make_figure.sh BUILD_DIR [WORKDIR]
#
# BUILD_DIR: a build directory of this repository in which the tools are built, e.g.
#   cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
#   cmake --build build -j2 --target nonlocal_smooth make_default_input evaluate_smoothing
# (configuring extracts CGAL's meshes, Debian package libcgal-demo, into BUILD_DIR/cgal_data).
# WORKDIR: where the point sets are written (default: a new temporary directory).
# Needs /usr/bin/python3 with numpy and matplotlib (python3-numpy, python3-matplotlib).
set -eu
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: doc/fig/make_figure.sh BUILD_DIR [WORKDIR]" >&2
  exit 2
fi
build=$1
here=$(cd "$(dirname "$0")" && pwd)
tools=$build/tools
mesh=$build/cgal_data/data/meshes/fandisk_large.off
for program in nonlocal_smooth make_default_input evaluate_smoothing; do
  if [ ! -x "$tools/$program" ]; then
    echo "make_figure.sh: $tools/$program not found: build it first" \
         "(cmake --build $build --target nonlocal_smooth make_default_input evaluate_smoothing)" >&2
    exit 1
  fi
done
if [ ! -f "$mesh" ]; then
  echo "make_figure.sh: $mesh not found (CGAL's data, extracted when $build was configured)" >&2
  exit 1
fi
work=${2:-$(mktemp -d)}
mkdir -p "$work"

# 10,000 points on fandisk_large.off, centroid at the origin, unit bounding-box diagonal, Gaussian
# noise of 1% of the diagonal, seed 1 (the main job's seed).
"$tools/make_default_input" "$mesh" "$work/fandisk" 10000 0.01 1
noisy=$work/fandisk_noisy.xyz
# The default call (the improved variant, 2 iterations), then the paper's variant with its default
# threshold and one iteration; K = 50 for both (the library's default for 10,000 points). One
# thread: the results do not depend on it, the stage times are those of one core.
"$tools/nonlocal_smooth" "$noisy" "$work/default.xyz" -k 50 --threads 1 --force
"$tools/nonlocal_smooth" "$noisy" "$work/paper.xyz" -k 50 --variant paper --theta 0.01 -n 1 --threads 1 --force
"$tools/evaluate_smoothing" "$work/fandisk_clean.xyz" "$work/fandisk_mesh.off" \
  "$noisy" "$work/default.xyz" "$work/paper.xyz"
/usr/bin/python3 "$here/make_figure.py" "$here/fandisk_cross_section.png" --z0 -0.03 --width 0.01 \
  "ground truth=$work/fandisk_clean.xyz" "noisy (1%)=$noisy" \
  "default (improved variant)=$work/default.xyz" "the paper's variant=$work/paper.xyz"
echo "make_figure.sh: wrote $here/fandisk_cross_section.png (point sets in $work)"
