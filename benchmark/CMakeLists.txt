# Quality and speed benchmarks. Timing lives here only, never in tests.
option(NONLOCAL_BENCHMARK_WITH_PCL "Compare with PCL's MovingLeastSquares if PCL is found (Debian libpcl-dev)" ON)

add_library(nonlocal_benchmark_runners STATIC nonlocal_runner.cpp peers.cpp)
target_include_directories(nonlocal_benchmark_runners PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The command lines and the nonlocal methods' keys go through the parser shared with the tool.
target_link_libraries(nonlocal_benchmark_runners PUBLIC nonlocal_support nonlocal_smoothing_options)

set(NONLOCAL_HAVE_PCL OFF)
if(NONLOCAL_BENCHMARK_WITH_PCL)
  # PCL's config loads VTK (an optional dependency of pcl_surface that MLS does not use); Debian's
  # VTK targets then need MPI::MPI_C and the generate step of the whole project fails. Keep VTK out
  # (directory scope: only this folder).
  set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
  find_package(PCL 1.10 QUIET COMPONENTS common search surface)
  if(PCL_FOUND)
    set(NONLOCAL_HAVE_PCL ON)
    # PCL in its own library: its headers and flags stay away from the CGAL translation units.
    add_library(nonlocal_benchmark_pcl STATIC pcl_mls.cpp)
    target_include_directories(nonlocal_benchmark_pcl PRIVATE ${PCL_INCLUDE_DIRS})
    target_compile_definitions(nonlocal_benchmark_pcl PRIVATE ${PCL_DEFINITIONS})
    target_link_libraries(nonlocal_benchmark_pcl PRIVATE ${PCL_LIBRARIES})
    target_compile_definitions(nonlocal_benchmark_runners PRIVATE NONLOCAL_HAVE_PCL)
    target_link_libraries(nonlocal_benchmark_runners PUBLIC nonlocal_benchmark_pcl)
    message(STATUS "Benchmark: PCL ${PCL_VERSION} found, MovingLeastSquares is compared")
  else()
    message(STATUS "Benchmark: PCL not found (Debian libpcl-dev), the pcl_mls rows are skipped")
  endif()
endif()

add_executable(nonlocal_quality_benchmark quality_benchmark.cpp)
target_link_libraries(nonlocal_quality_benchmark PRIVATE nonlocal_benchmark_runners)
target_compile_definitions(nonlocal_quality_benchmark PRIVATE
  NONLOCAL_MESH_DIR="${NONLOCAL_MESH_DIR}" NONLOCAL_BENCHMARK_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(nonlocal_speed_benchmark speed_benchmark.cpp)
target_link_libraries(nonlocal_speed_benchmark PRIVATE nonlocal_smoothing_options nonlocal_support)
target_include_directories(nonlocal_speed_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(nonlocal_speed_benchmark PRIVATE NONLOCAL_MESH_DIR="${NONLOCAL_MESH_DIR}")

# A run in tiles against the single run (benchmark/README.md, "Runs in tiles").
add_executable(nonlocal_tiled_vs_single tiled_vs_single.cpp)
target_link_libraries(nonlocal_tiled_vs_single PRIVATE nonlocal_support)
target_compile_definitions(nonlocal_tiled_vs_single PRIVATE NONLOCAL_MESH_DIR="${NONLOCAL_MESH_DIR}")

# The input of benchmark/run_tiled.sh.
add_executable(make_noisy_ply make_noisy_ply.cpp)
target_link_libraries(make_noisy_ply PRIVATE nonlocal_io nonlocal_support)

# Not on nonlocal_benchmark_pcl: PCL's headers and flags.
nonlocal_use_precompiled_headers(nonlocal_benchmark_runners nonlocal_quality_benchmark nonlocal_speed_benchmark
                                 nonlocal_tiled_vs_single make_noisy_ply)
nonlocal_use_compiled_pipelines(nonlocal_benchmark_runners nonlocal_quality_benchmark nonlocal_speed_benchmark
                                nonlocal_tiled_vs_single)

if(NONLOCAL_BUILD_TESTS)
  # Quick mode: 3000 points, one model, one noise level; checks the table, finiteness and that the
  # noisy input is worse than every smoother. No timing is checked.
  add_test(NAME benchmark.quick
           COMMAND nonlocal_quality_benchmark --quick --out ${CMAKE_CURRENT_BINARY_DIR}/quick_results)
  set_tests_properties(benchmark.quick PROPERTIES TIMEOUT 180 LABELS benchmark)
endif()

# The PUNet protocol of the denoising literature (its own data, tables and quick test).
add_subdirectory(punet)
# The scanner-like and the stability benchmarks (README "Scanner-like benchmark", "Stability benchmark").
add_subdirectory(scanner)
add_subdirectory(stability)
