# Unit tests (one per stage), whole-filter behaviour tests, the reference cross-check and the
# quality tests on CGAL's meshes.
function(nonlocal_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL_nonlocal_smoothing ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  nonlocal_use_precompiled_headers(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "NONLOCAL_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data;NONLOCAL_MESH_DIR=${NONLOCAL_MESH_DIR}")
endfunction()

# Stages of the paper's filter.
nonlocal_add_test(test_rpca_traits)
nonlocal_add_test(test_patches)
nonlocal_add_test(test_compact_patches)
nonlocal_add_test(test_bucket_select)
nonlocal_add_test(test_nearest_windows)
nonlocal_add_test(test_similar_patch_search)
nonlocal_add_test(test_canonical_alignment)
# The same checks on the portable (non-SIMD) form of the flip screening (not on the precompiled
# headers: they were compiled with the SIMD forms).
add_executable(test_canonical_alignment_portable test_canonical_alignment.cpp)
target_link_libraries(test_canonical_alignment_portable PRIVATE CGAL_nonlocal_smoothing)
target_include_directories(test_canonical_alignment_portable PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_canonical_alignment_portable PRIVATE CGAL_NONLOCAL_SMOOTHING_NO_SIMD)
add_test(NAME test_canonical_alignment_portable COMMAND test_canonical_alignment_portable)
nonlocal_add_test(test_canonical_mean_update)
# Stages of the improved (default) variant: oriented frames, height rings, noise level, update.
nonlocal_add_test(test_oriented_frames)
nonlocal_add_test(test_height_ring_descriptor)
nonlocal_add_test(test_normal_noise_estimation)
nonlocal_add_test(test_ring_count_histogram)
nonlocal_add_test(test_streaming_median)
nonlocal_add_test(test_normal_height_update)
nonlocal_add_test(test_move_damping)
nonlocal_add_test(test_risk_estimate)
# The improved variant's scale from the data, its sheet-following fits and their wide fits.
nonlocal_add_test(test_data_scale)
nonlocal_add_test(test_sheet_frames)
nonlocal_add_test(test_wide_fits)
# Shared by both pipelines: repeated positions, progress; the improved variant's storage order and
# the memory it frees.
nonlocal_add_test(test_normalized_frame)
nonlocal_add_test(test_distinct_positions)
nonlocal_add_test(test_hilbert_order)
nonlocal_add_test(test_progress)
nonlocal_add_test(test_point_loop)
nonlocal_add_test(test_freed_memory)
# The public function.
nonlocal_add_test(test_named_parameters)
nonlocal_add_test(test_variant_parameters)
nonlocal_add_test(test_nonlocal_smoothing)
nonlocal_add_test(test_tiling)
nonlocal_add_test(test_tiled_smoothing)
nonlocal_add_test(test_sequential_equals_parallel)
set_tests_properties(test_sequential_equals_parallel PROPERTIES SKIP_RETURN_CODE 77)
nonlocal_add_test(test_reference_crosscheck)
nonlocal_add_test(test_hostile_input)
nonlocal_add_test(test_thin_structures)
if(TARGET nonlocal_support)
  nonlocal_add_test(test_quality_real_data nonlocal_support)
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
