# The support code's tests, one program (cmake/NonlocalTestGroups.cmake): CTest test
# support.<test> runs <test>.cpp.
nonlocal_add_test_group(nonlocal_tests_support PREFIX support.
  TESTS test_support_metrics test_support_sampling
  LIBRARIES nonlocal_support)
nonlocal_use_precompiled_headers(nonlocal_tests_support)
target_include_directories(nonlocal_tests_support PRIVATE ${PROJECT_SOURCE_DIR}/test) # test_support.h: the checks
target_compile_definitions(nonlocal_tests_support PRIVATE NONLOCAL_MESH_DIR="${NONLOCAL_MESH_DIR}")
set_tests_properties(support.test_support_metrics support.test_support_sampling PROPERTIES TIMEOUT 120 LABELS support)

# The IO library from two threads at once (test_support_io.cpp); it writes in a scratch directory
# of its own under the build directory.
if(TARGET nonlocal_io)
  find_package(Threads REQUIRED)
  add_executable(test_support_io test_support_io.cpp)
  target_link_libraries(test_support_io PRIVATE nonlocal_io Threads::Threads)
  target_include_directories(test_support_io PRIVATE ${PROJECT_SOURCE_DIR}/test) # test_support.h: the checks
  nonlocal_use_precompiled_headers(test_support_io)
  add_test(NAME support.io_threads COMMAND test_support_io)
  set_tests_properties(support.io_threads PROPERTIES TIMEOUT 120 LABELS support)
endif()
