# The stability benchmark (README "Stability benchmark"): the output change under a perturbation of
# 1e-6 radius and a rounding to 1e-5 diagonal, of the default call and of jet_smooth_point_set.
get_directory_property(NONLOCAL_PUNET_DATA_DIR DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../punet
                       DEFINITION NONLOCAL_PUNET_DATA_DIR)
add_executable(nonlocal_stability_benchmark stability_benchmark.cpp)
target_link_libraries(nonlocal_stability_benchmark PRIVATE nonlocal_smoothing_options nonlocal_support)
target_include_directories(nonlocal_stability_benchmark PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/../include ${CMAKE_CURRENT_SOURCE_DIR}/../scanner)
target_compile_definitions(nonlocal_stability_benchmark PRIVATE
  NONLOCAL_MESH_DIR="${NONLOCAL_MESH_DIR}" NONLOCAL_PUNET_DATA_DIR="${NONLOCAL_PUNET_DATA_DIR}")
nonlocal_use_precompiled_headers(nonlocal_stability_benchmark)
nonlocal_use_compiled_pipelines(nonlocal_stability_benchmark)

if(NONLOCAL_BUILD_TESTS)
  # One PUNet cloud (when the data is there) and one scan at a quarter of the rays; --check fails on
  # a non-finite figure or two runs on the same input that differ. The targets are not checked here
  # (benchmark/results/stability/ has the figures). Exit code 77 (skip) without data.
  add_test(NAME benchmark.stability.quick
           COMMAND nonlocal_stability_benchmark --quick --skip-if-no-data
                   --out ${CMAKE_CURRENT_BINARY_DIR}/quick_results)
  set_tests_properties(benchmark.stability.quick PROPERTIES TIMEOUT 180 LABELS benchmark SKIP_RETURN_CODE 77)
endif()
