# The two pipelines and the default's choices, compiled once for the project's programs.
#
# Every translation unit that calls a public function would otherwise instantiate them itself (8 to
# 10 s of CPU each, g++ 12, -O3; more under the sanitizers); the package's tests, tool, Python module
# and benchmark programs have fifteen such translation units.
#
#   nonlocal_use_compiled_pipelines(target...)
#     The targets link nonlocal_compiled_pipelines and get CGAL_NONLOCAL_SMOOTHING_COMPILED_PIPELINES;
#     their sources include <CGAL/Nonlocal_smoothing/support/compiled_pipelines.h> instead of the
#     public headers. Not for a target of other SIMD macros or other code-generation options than
#     the library's (it would take the library's code).
#
# Off with -DNONLOCAL_COMPILE_PIPELINES_ONCE=OFF: each program then instantiates them itself, as a
# user's program does. The examples, the demo plugin, the header-compilation check and the install
# check never use the library.
option(NONLOCAL_COMPILE_PIPELINES_ONCE "Compile the pipelines once in a library for the project's programs" ON)

if(NONLOCAL_COMPILE_PIPELINES_ONCE)
  # Position-independent, with hidden symbols: the Python module links it too.
  add_library(nonlocal_compiled_pipelines STATIC
    ${PROJECT_SOURCE_DIR}/support/src/pipelines/pipelines_sequential.cpp
    ${PROJECT_SOURCE_DIR}/support/src/pipelines/pipelines_parallel.cpp)
  set_target_properties(nonlocal_compiled_pipelines PROPERTIES POSITION_INDEPENDENT_CODE ON
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(nonlocal_compiled_pipelines PUBLIC ${PROJECT_SOURCE_DIR}/support/include)
  target_compile_definitions(nonlocal_compiled_pipelines PUBLIC CGAL_NONLOCAL_SMOOTHING_COMPILED_PIPELINES)
  target_link_libraries(nonlocal_compiled_pipelines PUBLIC CGAL_nonlocal_smoothing)
endif()

function(nonlocal_use_compiled_pipelines)
  foreach(_target ${ARGN})
    if(TARGET nonlocal_compiled_pipelines)
      target_link_libraries(${_target} PRIVATE nonlocal_compiled_pipelines)
    else()
      target_include_directories(${_target} PRIVATE ${PROJECT_SOURCE_DIR}/support/include)
    endif()
  endforeach()
endfunction()
