# Documented examples (doc/ refers to them).
foreach(example nonlocal_smooth_point_set_3_ply nonlocal_smooth_vector_with_callback)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL_nonlocal_smoothing)
  nonlocal_use_precompiled_headers(${example})
  if(NONLOCAL_BUILD_TESTS)
    add_test(NAME example_${example} COMMAND ${example} ${CMAKE_CURRENT_SOURCE_DIR}/data/noisy_fandisk_3k.ply
             ${CMAKE_CURRENT_BINARY_DIR}/${example}_out.ply)
  endif()
endforeach()
