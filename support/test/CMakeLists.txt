foreach(_t test_support_metrics test_support_sampling)
  add_executable(${_t} ${_t}.cpp)
  target_link_libraries(${_t} PRIVATE nonlocal_support)
  nonlocal_use_precompiled_headers(${_t})
  target_include_directories(${_t} PRIVATE ${PROJECT_SOURCE_DIR}/test) # test_support.h: the checks
  target_compile_definitions(${_t} PRIVATE NONLOCAL_MESH_DIR="${NONLOCAL_MESH_DIR}")
  add_test(NAME support.${_t} COMMAND ${_t})
  set_tests_properties(support.${_t} PROPERTIES TIMEOUT 120 LABELS support)
endforeach()
