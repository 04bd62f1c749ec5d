#!/usr/bin/env bash
# The sanitizer job: bash scripts/run_sanitizer_tests.sh
#
# Builds the library tests, the command-line tool and its tests with AddressSanitizer and
# UndefinedBehaviorSanitizer into their own build directory and runs them with CTest. Any sanitizer
# report stops the test that hit it (halt/abort on the first error, no recovery), so it fails the
# run. The benchmark programs, the examples, the demo plugin and the header-compilation check are
# not built. Left out of the run:
# the quality tests on CGAL's meshes (tens of thousands of points, several minutes in a Release
# build, beyond the job's budget under ASan) and the install check (it builds an outside project
# with its own flags, nothing for the sanitizers to see).
#
# Installs the packages it needs (only the missing ones) as scripts/run_tests.sh does.
# Environment: NONLOCAL_ASAN_BUILD_DIR (default build-asan), JOBS (default 2).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${NONLOCAL_ASAN_BUILD_DIR:-$ROOT/build-asan}
JOBS=${JOBS:-2}
start=$(date +%s)

PACKAGES=(g++ ninja-build cmake libcgal-dev libcgal-demo libeigen3-dev libtbb-dev libboost-dev
          libboost-program-options-dev)
bash "$ROOT/scripts/install_packages.sh" "${PACKAGES[@]}"

SANITIZE="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# Ninja builds the listed targets side by side; the Makefile generator would build them one by one.
# -O1 -g1 (NDEBUG, as in the tests' Release build): the optimisation AddressSanitizer's manual
# suggests, and the line tables its stack traces need; it compiles in about half the CPU time of
# RelWithDebInfo's -O2 -g (the pipelines: 42 s against 78 s), and the tests run about 20% longer.
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$SANITIZE" \
  -DCMAKE_EXE_LINKER_FLAGS="$SANITIZE" -DCMAKE_SHARED_LINKER_FLAGS="$SANITIZE" \
  -DNONLOCAL_BUILD_TESTS=ON -DNONLOCAL_BUILD_TOOLS=ON \
  -DNONLOCAL_BUILD_EXAMPLES=OFF -DNONLOCAL_BUILD_BENCHMARKS=OFF -DNONLOCAL_BUILD_DEMO_PLUGIN=OFF
# Only what the run needs: not the header-compilation check (no code to run), the quality test or
# the main job's helpers. Every other target of the build is a test, the tool or their libraries.
SKIP='^(all|clean|depend|edit_cache|rebuild_cache|install|install/local|install/strip|list_install_components|test|nonlocal_header_check|nonlocal_tests_quality|make_default_input|evaluate_smoothing|make_noisy_ply|nonlocal_tiled_vs_single)$'
mapfile -t TARGETS < <(cmake --build "$BUILD" --target help | sed -n 's/^\([^ :/]*\): phony$/\1/p' | grep -v '\.a$' | grep -E -v "$SKIP")
cmake --build "$BUILD" -j "$JOBS" --target "${TARGETS[@]}"
echo "sanitizer build done after $(( $(date +%s) - start )) s"

# Every report goes to a file of its own as well as stopping its process: a test that runs the tool
# and expects it to fail (bad input, bad options) would otherwise take a sanitizer abort for the
# expected failure.
REPORTS="$BUILD/sanitizer_reports"
rm -rf "$REPORTS"
mkdir -p "$REPORTS"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:halt_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1:log_path=$REPORTS/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:abort_on_error=1:log_path=$REPORTS/ubsan"
# Smaller inputs where a test reads a size from the environment (test_hostile_input,
# test_similar_patch_search): sanitized code runs 5 to 20 times slower.
export NONLOCAL_SANITIZER_RUN=1

cd "$BUILD"
status=0
ctest --output-on-failure --timeout 900 -j "$JOBS" -E '^(test_quality_real_data|install_and_use)$' || status=$?

if [ -n "$(ls -A "$REPORTS")" ]; then
  echo "sanitizer reports:"
  for f in "$REPORTS"/*; do
    echo "== $f"
    cat "$f"
  done
  status=1
fi
echo "sanitizer job done after $(( $(date +%s) - start )) s"
exit $status
