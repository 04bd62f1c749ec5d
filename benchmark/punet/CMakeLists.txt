# The PUNet denoising protocol of the point-cloud denoising literature (README "PUNet protocol").
# The data: the archive of the 33 training shapes, unpacked at configure time into the build dir
# (never into the sources); the benchmark also takes any directory of that layout (--data).
set(NONLOCAL_PUNET_ARCHIVE "${PROJECT_SOURCE_DIR}/../shared/data/punet_train.tar.xz" CACHE FILEPATH
  "PUNet training archive (punet_train/meshes, punet_train/pointclouds/{10000,50000}_poisson)")
set(NONLOCAL_PUNET_DATA_DIR ${CMAKE_CURRENT_BINARY_DIR}/data/punet_train)
if(EXISTS ${NONLOCAL_PUNET_ARCHIVE} AND NOT EXISTS ${NONLOCAL_PUNET_DATA_DIR}/meshes)
  file(ARCHIVE_EXTRACT INPUT ${NONLOCAL_PUNET_ARCHIVE} DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/data)
endif()
if(NOT EXISTS ${NONLOCAL_PUNET_DATA_DIR}/meshes)
  message(STATUS "Benchmark: no PUNet data (${NONLOCAL_PUNET_ARCHIVE}), benchmark.punet.quick will be skipped")
endif()

add_executable(nonlocal_punet_benchmark punet_benchmark.cpp)
target_link_libraries(nonlocal_punet_benchmark PRIVATE nonlocal_benchmark_runners)
target_compile_definitions(nonlocal_punet_benchmark PRIVATE
  NONLOCAL_PUNET_DATA_DIR="${NONLOCAL_PUNET_DATA_DIR}" NONLOCAL_PUNET_BENCHMARK_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
nonlocal_use_precompiled_headers(nonlocal_punet_benchmark)

if(NONLOCAL_BUILD_TESTS)
  add_executable(test_punet_protocol test_punet_protocol.cpp)
  target_link_libraries(test_punet_protocol PRIVATE nonlocal_support)
  target_include_directories(test_punet_protocol PRIVATE ${PROJECT_SOURCE_DIR}/test) # test_support.h
  nonlocal_use_precompiled_headers(test_punet_protocol)
  add_test(NAME support.test_punet_protocol COMMAND test_punet_protocol)
  set_tests_properties(support.test_punet_protocol PROPERTIES TIMEOUT 120 LABELS support)

  # A few shapes at 10k points, one noise level, small grids; --check fails on a non-finite score,
  # a noisy row off the protocol's magnitude, or a default call that does not improve on the noisy
  # input. Exit code 77 (skip) when the data is absent.
  add_test(NAME benchmark.punet.quick
           COMMAND nonlocal_punet_benchmark --quick --skip-if-no-data
                   --out ${CMAKE_CURRENT_BINARY_DIR}/quick_results)
  set_tests_properties(benchmark.punet.quick PROPERTIES TIMEOUT 180 LABELS benchmark SKIP_RETURN_CODE 77
                       COST 55)
endif()
