#!/bin/sh
# Builds the reference and user manual (build-docs/html/index.html) and fails if Doxygen wrote any
# warning (the warnings are in build-docs/doxygen_warnings.log). Run from anywhere; needs Debian's
# doxygen.
#   bash doc/build_docs.sh
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=build-docs
log=$out/doxygen_warnings.log
rm -rf "$out/html"
mkdir -p "$out"
: > "$log"
doxygen doc/Doxyfile
if [ -s "$log" ]; then
  echo "doc/build_docs.sh: $(wc -l < "$log") Doxygen warning line(s), see $root/$log:" >&2
  cat "$log" >&2
  exit 1
fi
echo "doc/build_docs.sh: no warnings; open $root/$out/html/index.html"
