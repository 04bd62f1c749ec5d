# Precompiled headers for the project's own programs (tests, tools, examples, benchmarks).
#
# Parsing the CGAL, Eigen and Boost headers the package and its programs include costs about 8 s of
# CPU per translation unit (g++ 12, -O3), more than compiling most unit tests' own code; precompiled
# once, they load in about 2 s.
#
#   nonlocal_use_precompiled_headers(target...)
#     The targets reuse the one precompiled header of nonlocal_precompiled_headers (GCC and Clang
#     take a precompiled header only when it was built with the same compile options: a target of
#     other flags, e.g. position-independent code or other SIMD macros, must not be listed; GCC then
#     falls back to the headers themselves, silently, and nothing is gained).
#   nonlocal_precompile_headers(target [EXTRA header...])
#     The target gets a precompiled header of its own, for targets of other compile options (the
#     Python module), with the same headers and the extra ones.
#
# Off with -DNONLOCAL_PRECOMPILE_HEADERS=OFF. Never on the header-compilation check
# (test/CMakeLists.txt): a header's missing #include would go unnoticed.
option(NONLOCAL_PRECOMPILE_HEADERS "Precompile CGAL's, Eigen's and the package's headers for the project's programs" ON)

set(NONLOCAL_PRECOMPILED_HEADERS
  <algorithm> <array> <atomic> <chrono> <cmath> <cstdint> <cstdlib> <cstring> <fstream> <functional>
  <iostream> <limits> <memory> <mutex> <numeric> <optional> <random> <sstream> <string> <thread>
  <utility> <vector>
  <Eigen/Core> <Eigen/Cholesky> <Eigen/Eigenvalues> <Eigen/Geometry>
  <boost/heap/d_ary_heap.hpp> <boost/iterator/function_output_iterator.hpp>
  <boost/property_map/function_property_map.hpp> <boost/range/counting_range.hpp>
  <boost/range/iterator_range.hpp>
  <CGAL/Exact_predicates_inexact_constructions_kernel.h> <CGAL/Simple_cartesian.h>
  <CGAL/Named_function_parameters.h> <CGAL/boost/graph/named_params_helper.h>
  <CGAL/property_map.h> <CGAL/for_each.h> <CGAL/hilbert_sort.h> <CGAL/Spatial_sort_traits_adapter_3.h>
  <CGAL/Point_set_processing_3/internal/Neighbor_query.h>
  <CGAL/Point_set_processing_3/internal/Callback_wrapper.h>
  <CGAL/Point_set_3.h>)
# Not the package's own headers: most of their cost is the instantiation, at the end of every
# translation unit, of the templates their inline functions use (GCC's "deferred" phase), which a
# precompiled header does not save; the unit tests of single stages would pay it for the whole
# package.

if(NONLOCAL_PRECOMPILE_HEADERS)
  set(_source ${CMAKE_CURRENT_BINARY_DIR}/nonlocal_precompiled_headers.cpp)
  if(NOT EXISTS ${_source})
    file(WRITE ${_source} "// The translation unit that builds the precompiled header.\n")
  endif()
  add_library(nonlocal_precompiled_headers OBJECT ${_source})
  target_link_libraries(nonlocal_precompiled_headers PRIVATE CGAL_nonlocal_smoothing)
  target_precompile_headers(nonlocal_precompiled_headers PRIVATE ${NONLOCAL_PRECOMPILED_HEADERS})
endif()

function(nonlocal_use_precompiled_headers)
  if(TARGET nonlocal_precompiled_headers)
    foreach(_target ${ARGN})
      target_precompile_headers(${_target} REUSE_FROM nonlocal_precompiled_headers)
    endforeach()
  endif()
endfunction()

function(nonlocal_precompile_headers target)
  cmake_parse_arguments(PARSE_ARGV 1 _arg "" "" "EXTRA")
  if(NONLOCAL_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} PRIVATE ${_arg_EXTRA} ${NONLOCAL_PRECOMPILED_HEADERS})
  endif()
endfunction()
