cmake_minimum_required(VERSION 3.16)
project(CGAL_nonlocal_smoothing VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NONLOCAL_BUILD_TESTS "Build the unit and quality tests" ON)
option(NONLOCAL_BUILD_EXAMPLES "Build the examples" ON)
option(NONLOCAL_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(NONLOCAL_BUILD_TOOLS "Build the nonlocal_smooth command-line tool" ON)
option(NONLOCAL_BUILD_PYTHON "Build the Python module cgal_nonlocal_smoothing (pybind11, NumPy)" OFF)
option(NONLOCAL_BUILD_DEMO_PLUGIN "Build the CGAL Polyhedron demo plugin (builds the demo core, ~5 min)" OFF)

# CGAL 5.5 includes Boost headers that Boost 1.81 deprecated (e.g. boost/function_output_iterator.hpp):
# each translation unit would print their "This header is deprecated" pragma messages. Silenced for
# this project's targets only; the exported target leaves its users' Boost settings alone.
add_compile_definitions(BOOST_ALLOW_DEPRECATED_HEADERS)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)
if(NOT TARGET CGAL::TBB_support)
  message(WARNING "TBB not found: CGAL::Parallel_tag falls back to sequential code")
endif()

# The package itself: header-only, one imported target for users.
add_library(CGAL_nonlocal_smoothing INTERFACE)
add_library(CGAL_nonlocal_smoothing::CGAL_nonlocal_smoothing ALIAS CGAL_nonlocal_smoothing)
target_include_directories(CGAL_nonlocal_smoothing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(CGAL_nonlocal_smoothing INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(CGAL_nonlocal_smoothing INTERFACE CGAL::TBB_support)
endif()

include(cmake/NonlocalPrecompiledHeaders.cmake)
include(cmake/NonlocalCompiledPipelines.cmake)
include(cmake/NonlocalTestGroups.cmake)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_nonlocal_smoothing EXPORT CGAL_nonlocal_smoothingTargets)
set(NONLOCAL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_nonlocal_smoothing)
install(EXPORT CGAL_nonlocal_smoothingTargets
  NAMESPACE CGAL_nonlocal_smoothing::
  DESTINATION ${NONLOCAL_CMAKE_DIR})
configure_package_config_file(cmake/CGAL_nonlocal_smoothingConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_nonlocal_smoothingConfig.cmake
  INSTALL_DESTINATION ${NONLOCAL_CMAKE_DIR})
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_nonlocal_smoothingConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_nonlocal_smoothingConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_nonlocal_smoothingConfigVersion.cmake
  DESTINATION ${NONLOCAL_CMAKE_DIR})

# Real data: CGAL's data set as shipped by Debian's libcgal-demo.
set(NONLOCAL_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
  "CGAL data archive (Debian package libcgal-demo)")
set(NONLOCAL_DATA_DIR ${CMAKE_CURRENT_BINARY_DIR}/cgal_data)
if(EXISTS ${NONLOCAL_CGAL_DATA_ARCHIVE} AND NOT EXISTS ${NONLOCAL_DATA_DIR}/data/meshes)
  file(MAKE_DIRECTORY ${NONLOCAL_DATA_DIR})
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf ${NONLOCAL_CGAL_DATA_ARCHIVE}
                  WORKING_DIRECTORY ${NONLOCAL_DATA_DIR} RESULT_VARIABLE _untar)
endif()
set(NONLOCAL_MESH_DIR ${NONLOCAL_DATA_DIR}/data/meshes)

if(NONLOCAL_BUILD_TESTS)
  enable_testing()
endif()

# Test/benchmark/tool support code (sampling, noise, metrics): not installed.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/support/CMakeLists.txt)
  add_subdirectory(support)
endif()

# The tool's command line, shared by the tool and the Python module.
if(NONLOCAL_BUILD_TOOLS OR NONLOCAL_BUILD_PYTHON)
  include(tools/command_line.cmake)
endif()

# Before test/, whose install check imports the installed module.
if(NONLOCAL_BUILD_PYTHON)
  add_subdirectory(python)
endif()

foreach(_sub test examples benchmark tools)
  string(TOUPPER ${_sub} _SUB)
  if(_sub STREQUAL "test")
    set(_opt NONLOCAL_BUILD_TESTS)
  elseif(_sub STREQUAL "benchmark")
    set(_opt NONLOCAL_BUILD_BENCHMARKS)
  else()
    set(_opt NONLOCAL_BUILD_${_SUB})
  endif()
  if(${_opt} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_sub}/CMakeLists.txt)
    add_subdirectory(${_sub})
  endif()
endforeach()
if(NONLOCAL_BUILD_PYTHON AND NONLOCAL_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/python)
endif()
if(NONLOCAL_BUILD_DEMO_PLUGIN)
  add_subdirectory(demo)
endif()
