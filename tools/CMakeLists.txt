# The nonlocal_smooth command-line tool, the helpers of the main job, and their tests.

# The command line itself is the library nonlocal_command_line (command_line.cmake, shared with the
# Python module); the tool adds its progress display, its signal handling and its instantiations
# of the algorithm, in separate files so that they compile in parallel.
add_executable(nonlocal_smooth
  src/nonlocal_smooth.cpp
  src/interrupt.cpp
  src/smooth.cpp
  src/smooth_sequential.cpp
  src/smooth_parallel.cpp)
target_link_libraries(nonlocal_smooth PRIVATE nonlocal_command_line CGAL_nonlocal_smoothing nonlocal_support_headers)
nonlocal_use_precompiled_headers(nonlocal_smooth)
nonlocal_use_compiled_pipelines(nonlocal_smooth)
install(TARGETS nonlocal_smooth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The main job's helpers (tools/main_job.sh): not installed.
if(TARGET nonlocal_support)
  add_executable(make_default_input src/make_default_input.cpp)
  target_link_libraries(make_default_input PRIVATE nonlocal_io nonlocal_smoothing_options nonlocal_support)
  nonlocal_use_precompiled_headers(make_default_input)
  add_executable(evaluate_smoothing src/evaluate_smoothing.cpp)
  target_link_libraries(evaluate_smoothing PRIVATE nonlocal_io nonlocal_support)
  nonlocal_use_precompiled_headers(evaluate_smoothing)
endif()

if(NONLOCAL_BUILD_TESTS)
  add_subdirectory(test)
endif()
