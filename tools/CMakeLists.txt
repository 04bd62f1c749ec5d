# The nonlocal_smooth command-line tool, the helpers of the main job, and their tests.

# Everything but the algorithm call: small and quick to compile, shared with the unit tests.
add_library(nonlocal_smooth_cli STATIC
  src/command_line.cpp
  src/options.cpp
  src/point_set_io.cpp
  src/progress.cpp
  src/interrupt.cpp
  src/tile_files.cpp)
target_include_directories(nonlocal_smooth_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The algorithm's options are parsed by the code shared with the benchmark programs (support/).
target_link_libraries(nonlocal_smooth_cli PUBLIC CGAL::CGAL nonlocal_smoothing_options)
target_compile_definitions(nonlocal_smooth_cli PRIVATE NONLOCAL_SMOOTH_VERSION="${PROJECT_VERSION}")

# The two instantiations of the algorithm are in separate files so that they compile in parallel.
add_executable(nonlocal_smooth
  src/nonlocal_smooth.cpp
  src/smooth.cpp
  src/smooth_sequential.cpp
  src/smooth_parallel.cpp
  src/tiled_run.cpp)
target_link_libraries(nonlocal_smooth PRIVATE nonlocal_smooth_cli CGAL_nonlocal_smoothing nonlocal_support)
nonlocal_use_precompiled_headers(nonlocal_smooth_cli nonlocal_smooth)
install(TARGETS nonlocal_smooth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The main job's helpers (tools/main_job.sh): not installed.
if(TARGET nonlocal_support)
  add_executable(make_default_input src/make_default_input.cpp)
  target_link_libraries(make_default_input PRIVATE nonlocal_smooth_cli nonlocal_support)
  nonlocal_use_precompiled_headers(make_default_input)
  add_executable(evaluate_smoothing src/evaluate_smoothing.cpp)
  target_link_libraries(evaluate_smoothing PRIVATE nonlocal_smooth_cli nonlocal_support)
  nonlocal_use_precompiled_headers(evaluate_smoothing)
endif()

if(NONLOCAL_BUILD_TESTS)
  add_subdirectory(test)
endif()
