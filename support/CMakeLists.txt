# Support code shared by tests, benchmarks and tools (not part of the installed package). Its
# headers alone (nonlocal_support_headers) for the libraries below and the tool.
add_library(nonlocal_support_headers INTERFACE)
target_include_directories(nonlocal_support_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nonlocal_support_headers INTERFACE CGAL_nonlocal_smoothing)

# Mesh sampling, noise, metrics, compiled once (src/mesh_sampling.cpp, src/metrics.cpp): CGAL's mesh
# readers, face triangulation and AABB tree then stay out of the programs that use them.
add_library(nonlocal_support STATIC src/mesh_sampling.cpp src/metrics.cpp)
target_link_libraries(nonlocal_support PUBLIC nonlocal_support_headers)

# The command-line options of the algorithm's parameters, shared by the tool and the benchmark
# programs (smoothing_options.h) and by the Python module's command line; only they need
# Boost.Program_options. Position-independent, for the Python module.
if(NONLOCAL_BUILD_TOOLS OR NONLOCAL_BUILD_BENCHMARKS OR NONLOCAL_BUILD_PYTHON)
  find_package(Boost REQUIRED COMPONENTS program_options)
  add_library(nonlocal_smoothing_options STATIC src/smoothing_options.cpp)
  set_target_properties(nonlocal_smoothing_options PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(nonlocal_smoothing_options PUBLIC nonlocal_support_headers Boost::program_options)

  # Point-set files (PLY, XYZ, PWN, OFF) through CGAL's readers and writers, atomic writes, and the
  # files of a run in tiles (include/CGAL/Nonlocal_smoothing/support/io/), for the tool, the Python
  # module and the benchmark programs. No process-wide state: safe from several threads on different
  # files. Position-independent, for the Python module.
  add_library(nonlocal_io STATIC src/io/atomic_file.cpp src/io/point_set_io.cpp src/io/tile_files.cpp)
  set_target_properties(nonlocal_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(nonlocal_io PUBLIC nonlocal_support_headers CGAL::CGAL)
endif()

if(NONLOCAL_BUILD_TESTS)
  add_subdirectory(test)
endif()
