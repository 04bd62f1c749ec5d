# The nonlocal_smooth tool's command line as a library, nonlocal_command_line: its options, checks,
# runs (whole or in tiles) and summaries, the same for the tool and for the Python module's
# `python3 -m cgal_nonlocal_smoothing`, which both link it; headers in tools/include/. The smoothing
# it runs (nonlocal_smooth_tool/smooth.h) is defined by each program that links it, with its own
# instantiations of the algorithm. Position-independent, for the Python module. Included by the top
# level when the tool or the Python module is built.
add_library(nonlocal_command_line STATIC
  ${CMAKE_CURRENT_LIST_DIR}/src/command_line.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/options.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/progress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/tiled_run.cpp)
set_target_properties(nonlocal_command_line PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(nonlocal_command_line PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
# The files go through the IO library, the algorithm's options through the parser shared with the
# benchmark programs (support/).
target_link_libraries(nonlocal_command_line PUBLIC nonlocal_io nonlocal_smoothing_options)
target_compile_definitions(nonlocal_command_line PRIVATE NONLOCAL_SMOOTH_VERSION="${PROJECT_VERSION}")
