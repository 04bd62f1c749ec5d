#!/usr/bin/env bash
# Installs the package from a configured build tree into a fresh prefix, then configures, builds and
# runs the outside project of this directory against the installed package only. With PYTHON and
# the module's install directory (relative to the prefix), also imports the installed Python module.
# Usage: run.sh BUILD_DIR WORK_DIR [PYTHON PYTHON_INSTALL_DIR]
set -euo pipefail
BUILD=$1
WORK=$2
PYTHON=${3:-}
PYTHON_INSTALL_DIR=${4:-}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$WORK"
mkdir -p "$WORK"
cmake --install "$BUILD" --prefix "$WORK/prefix" >"$WORK/install.log"
test -f "$WORK/prefix/include/CGAL/nonlocal_position_smooth_point_set.h"
test -f "$WORK/prefix/include/CGAL/Nonlocal_smoothing/internal/improved/improved_pipeline.h"
if [ -e "$WORK/prefix/include/CGAL/Point_set_processing_3" ]; then
  echo "install_check: the package installed files into CGAL's own Point_set_processing_3 folder" >&2
  exit 1
fi
cmake -S "$HERE" -B "$WORK/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$WORK/prefix" >"$WORK/configure.log"
cmake --build "$WORK/build" >"$WORK/build.log"
"$WORK/build/use_installed_package"
if [ -n "$PYTHON" ]; then
  # From another directory, so that nothing but PYTHONPATH can lead to the module.
  (cd "$WORK" && PYTHONPATH="$WORK/prefix/$PYTHON_INSTALL_DIR" PYTHONDONTWRITEBYTECODE=1 \
     "$PYTHON" "$HERE/use_installed_module.py" "$WORK/prefix")
fi
