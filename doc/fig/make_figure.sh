#!/bin/sh
# Regenerates doc/fig/fandisk_cross_section.png (the user manual's figure) and prints the Chamfer
# distances quoted in its caption. Needs a built `nonlocal_smooth` (tools/) and CGAL's meshes.
#   doc/fig/make_figure.sh TOOL MESH_DIR [WORKDIR]
# e.g. doc/fig/make_figure.sh build-doc/tools/nonlocal_smooth build-doc/cgal_data/data/meshes
set -eu
tool=$1
meshes=$2
work=${3:-/tmp/nonlocal_doc_figure}
here=$(cd "$(dirname "$0")" && pwd)
ref=/work/shared/reference
mkdir -p "$work"
/usr/bin/python3 "$ref/prepare.py" "$meshes/fandisk_large.off" "$work" --n 10000 --levels 0.01 --seed 0
noisy=$work/fandisk_large_n0.010.xyz
# The library's defaults (the paper's filter) with K = 50, theta = 0.01, one iteration; then the
# improved variant. One thread: the results do not depend on it.
"$tool" "$noisy" "$work/default.xyz" -k 50 --theta 0.01 --threads 1 --force
"$tool" "$noisy" "$work/improved.xyz" -k 50 --variant improved --threads 1 --force
for f in "$noisy" "$work/default.xyz" "$work/improved.xyz"; do
  /usr/bin/python3 "$ref/metrics.py" "$work/fandisk_large_gt.xyz" "$f"
done
/usr/bin/python3 "$here/make_figure.py" "$here/fandisk_cross_section.png" --z0 0.0 --width 0.02 \
  "ground truth=$work/fandisk_large_gt.xyz" "noisy (1%)=$noisy" \
  "paper's filter (defaults)=$work/default.xyz" "improved variant=$work/improved.xyz"
