# Support code shared by tests, benchmarks and tools: mesh sampling, noise, metrics.
# Not part of the installed package.
add_library(nonlocal_support INTERFACE)
target_include_directories(nonlocal_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nonlocal_support INTERFACE CGAL_nonlocal_smoothing)

if(NONLOCAL_BUILD_TESTS)
  add_subdirectory(test)
endif()
