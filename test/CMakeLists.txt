# Unit tests (one per stage), whole-filter behaviour tests, the reference cross-check and the
# quality tests on CGAL's meshes.

# The unit tests, one CTest test each, in one program per group of stages
# (cmake/NonlocalTestGroups.cmake): `nonlocal_tests_<group> <test>` runs the test <test>.cpp.
# COMPILED_PIPELINES: the tests call the public functions, whose pipelines the program takes from
# nonlocal_compiled_pipelines.
function(nonlocal_add_test_group_here executable)
  cmake_parse_arguments(PARSE_ARGV 1 _arg "COMPILED_PIPELINES" "" "")
  set(_pipelines)
  if(_arg_COMPILED_PIPELINES)
    set(_pipelines COMPILED_PIPELINES)
  endif()
  nonlocal_add_test_group(${executable} TESTS ${_arg_UNPARSED_ARGUMENTS} ${_pipelines})
  nonlocal_use_precompiled_headers(${executable})
  set_tests_properties(${_arg_UNPARSED_ARGUMENTS} PROPERTIES ENVIRONMENT "NONLOCAL_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data;NONLOCAL_MESH_DIR=${NONLOCAL_MESH_DIR}")
endfunction()

# Stages of the paper's filter.
nonlocal_add_test_group_here(nonlocal_tests_paper_stages
  test_rpca_traits
  test_patches
  test_compact_patches
  test_bucket_select
  test_nearest_windows
  test_similar_patch_search
  test_canonical_alignment
  test_canonical_mean_update)
# The same checks on the portable (non-SIMD) form of the flip screening (not on the precompiled
# headers: they were compiled with the SIMD forms).
add_executable(test_canonical_alignment_portable test_canonical_alignment.cpp)
target_link_libraries(test_canonical_alignment_portable PRIVATE CGAL_nonlocal_smoothing)
target_include_directories(test_canonical_alignment_portable PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_canonical_alignment_portable PRIVATE CGAL_NONLOCAL_SMOOTHING_NO_SIMD)
add_test(NAME test_canonical_alignment_portable COMMAND test_canonical_alignment_portable)
# Stages of the improved (default) variant: oriented frames, height rings, noise level, update;
# its scale from the data, its sheet-following fits and their wide fits.
nonlocal_add_test_group_here(nonlocal_tests_improved_stages COMPILED_PIPELINES
  test_oriented_frames
  test_height_ring_descriptor
  test_normal_noise_estimation
  test_ring_count_histogram
  test_streaming_median
  test_normal_height_update
  test_move_damping
  test_risk_estimate
  test_data_scale
  test_sheet_frames
  test_wide_fits)
# Shared by both pipelines: repeated positions, progress; the improved variant's storage order and
# the memory it frees.
nonlocal_add_test_group_here(nonlocal_tests_shared_stages
  test_normalized_frame
  test_distinct_positions
  test_hilbert_order
  test_progress
  test_point_loop
  test_freed_memory)
# The public function: its parameters, its results, its runs in tiles.
nonlocal_add_test_group_here(nonlocal_tests_public_function COMPILED_PIPELINES
  test_named_parameters
  test_variant_parameters
  test_nonlocal_smoothing
  test_tiling
  test_tiled_smoothing
  test_sequential_equals_parallel)
# The public function against the reference implementation, on hostile and thin inputs.
nonlocal_add_test_group_here(nonlocal_tests_public_inputs COMPILED_PIPELINES
  test_reference_crosscheck
  test_hostile_input
  test_thin_structures)
set_tests_properties(test_sequential_equals_parallel PROPERTIES SKIP_RETURN_CODE 77)
if(TARGET nonlocal_support)
  nonlocal_add_test_group_here(nonlocal_tests_quality COMPILED_PIPELINES test_quality_real_data)
  target_link_libraries(nonlocal_tests_quality PRIVATE nonlocal_support)
endif()

# The installed package, used by an outside project through find_package(); with the Python
# module, the installed module is imported too.
set(_install_check_python)
if(NONLOCAL_BUILD_PYTHON)
  set(_install_check_python ${NONLOCAL_PYTHON_EXECUTABLE} ${NONLOCAL_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install_and_use
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_check/run.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install_check ${_install_check_python})

# The longest tests start first under ctest -j (COST: their seconds in a Release build); CTest
# learns the others' times after a first run.
set_tests_properties(install_and_use PROPERTIES COST 130)
set_tests_properties(test_hostile_input PROPERTIES COST 125)
set_tests_properties(test_tiled_smoothing PROPERTIES COST 40)
set_tests_properties(test_nonlocal_smoothing PROPERTIES COST 27)
set_tests_properties(test_thin_structures PROPERTIES COST 20)

# Every installed header compiles on its own (CGAL's header-check convention): one translation
# unit per header, built with the tests, so a missing #include fails the build (hence no
# precompiled headers here).
file(GLOB_RECURSE nonlocal_headers RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/CGAL/*.h)
set(nonlocal_header_sources)
foreach(header ${nonlocal_headers})
  string(MAKE_C_IDENTIFIER ${header} stem)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${stem}.cpp)
  set(content "#include <${header}>\n")
  set(old "")
  if(EXISTS ${source})
    file(READ ${source} old)
  endif()
  if(NOT old STREQUAL content) # rewrite only when it changes: no rebuild at every configure
    file(WRITE ${source} "${content}")
  endif()
  list(APPEND nonlocal_header_sources ${source})
endforeach()
add_library(nonlocal_header_check OBJECT ${nonlocal_header_sources})
target_link_libraries(nonlocal_header_check PRIVATE CGAL_nonlocal_smoothing)
