#!/usr/bin/env bash
# The tool's readers on 3,000 damaged files (tools/test/reader_mutation_test.cpp says how they are
# made and judged); writes the counts to results.txt beside this script.
#   bash benchmark/reader_mutation/run.sh [BUILD_DIR]     (default build/; MUTANTS=N to change the count)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
cmake --build "$build" --target reader_mutation_test -j "${JOBS:-2}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
"$build/tools/test/reader_mutation_test" "$work" --mutants "${MUTANTS:-3000}" --report "$here/results.txt" || status=$?
echo "counts written to $here/results.txt"
exit $status
