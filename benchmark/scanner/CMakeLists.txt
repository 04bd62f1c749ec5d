# The scanner-like benchmark (README "Scanner-like benchmark"): CGAL's meshes and the PUNet meshes
# (benchmark/punet/CMakeLists.txt unpacks them; any directory of that layout with --punet-data)
# sampled by a simulated scanner.
# The PUNet data directory, as benchmark/punet/ set it (a variable of that directory's scope).
get_directory_property(NONLOCAL_PUNET_DATA_DIR DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../punet
                       DEFINITION NONLOCAL_PUNET_DATA_DIR)
add_executable(nonlocal_scanner_benchmark scanner_benchmark.cpp)
target_link_libraries(nonlocal_scanner_benchmark PRIVATE nonlocal_benchmark_runners)
target_include_directories(nonlocal_scanner_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(nonlocal_scanner_benchmark PRIVATE
  NONLOCAL_MESH_DIR="${NONLOCAL_MESH_DIR}" NONLOCAL_PUNET_DATA_DIR="${NONLOCAL_PUNET_DATA_DIR}"
  NONLOCAL_SCANNER_BENCHMARK_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
nonlocal_use_precompiled_headers(nonlocal_scanner_benchmark)

if(NONLOCAL_BUILD_TESTS)
  add_executable(test_scanner_simulation test_scanner_simulation.cpp)
  target_link_libraries(test_scanner_simulation PRIVATE nonlocal_support)
  target_include_directories(test_scanner_simulation PRIVATE ${PROJECT_SOURCE_DIR}/test) # test_support.h
  nonlocal_use_precompiled_headers(test_scanner_simulation)
  add_test(NAME benchmark.test_scanner_simulation COMMAND test_scanner_simulation)
  set_tests_properties(benchmark.test_scanner_simulation PROPERTIES TIMEOUT 120 LABELS benchmark)

  # Three shapes (two of CGAL's, one of PUNet's when its data is there) at 1% noise; --check fails on
  # a non-finite score, a scan off the protocol's size, or a default call
  # that does not improve on the noisy input. Exit code 77 (skip) when no mesh is found.
  add_test(NAME benchmark.scanner.quick
           COMMAND nonlocal_scanner_benchmark --quick --skip-if-no-data
                   --out ${CMAKE_CURRENT_BINARY_DIR}/quick_results)
  set_tests_properties(benchmark.scanner.quick PROPERTIES TIMEOUT 180 LABELS benchmark SKIP_RETURN_CODE 77)
endif()
