# Tests of the nonlocal_smooth tool: fast (a few hundred points, small K), deterministic.

# The top level enables testing only when test/ exists; do it here too, as support/ does.
enable_testing()

add_executable(test_tool_units test_tool_units.cpp)
target_link_libraries(test_tool_units PRIVATE nonlocal_command_line)
target_include_directories(test_tool_units PRIVATE ${PROJECT_SOURCE_DIR}/test) # test_support.h: the checks
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME tool_units COMMAND sh -c
         "rm -rf '${_work}/units' && mkdir -p '${_work}/units' && exec '$<TARGET_FILE:test_tool_units>' '${_work}/units'")

foreach(_case help ply_properties ply_encoding text_formats bad_input bad_options overwrite in_place
              interrupt summary variants threads tiles)
  add_test(NAME tool_cli_${_case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:nonlocal_smooth> ${_work}/cli ${_case})
endforeach()

# The tool's run in tiles equals the library's (tools/test/test_tiled_tool.cpp).
add_executable(test_tiled_tool test_tiled_tool.cpp)
target_link_libraries(test_tiled_tool PRIVATE CGAL_nonlocal_smoothing)
nonlocal_use_compiled_pipelines(test_tiled_tool)
target_include_directories(test_tiled_tool PRIVATE ${PROJECT_SOURCE_DIR}/test)
add_test(NAME tool_tiled_run COMMAND sh -c
         "rm -rf '${_work}/tiled' && mkdir -p '${_work}/tiled' && exec '$<TARGET_FILE:test_tiled_tool>' '$<TARGET_FILE:nonlocal_smooth>' '${_work}/tiled'")
set_tests_properties(tool_tiled_run PROPERTIES COST 25) # among the first under ctest -j

# The readers on a few thousand damaged files (tools/test/reader_mutation_test.cpp); the full run
# with its counts is benchmark/reader_mutation/run.sh.
add_executable(reader_mutation_test reader_mutation_test.cpp)
target_link_libraries(reader_mutation_test PRIVATE nonlocal_io)
nonlocal_use_precompiled_headers(test_tool_units test_tiled_tool reader_mutation_test)
add_test(NAME tool_reader_mutation COMMAND sh -c
         "rm -rf '${_work}/mutation' && exec '$<TARGET_FILE:reader_mutation_test>' '${_work}/mutation' --mutants 400")
