# Polyhedron demo plugin for CGAL::nonlocal_position_smooth_point_set.
#
# CGAL's Polyhedron demo is not installed as a library by Debian: its sources
# ship in libcgal-demo's demo.tar.gz. We extract them at configure time and add
# the demo's own CMake project EXCLUDE_FROM_ALL, so that only the targets our
# plugin needs (the Polyhedron_3 program, its framework, the point set item and
# the point set IO plugins) get built, not the ~100 other plugins.

set(NONLOCAL_CGAL_DEMO_ARCHIVE "/usr/share/doc/libcgal-dev/demo.tar.gz" CACHE FILEPATH
  "CGAL demo sources archive (Debian package libcgal-demo)")
option(NONLOCAL_DEMO_PLY_PLUGIN
  "Also build the demo's PLY IO plugin (pulls in the surface mesh items, ~doubles the build)" OFF)

if(NOT EXISTS ${NONLOCAL_CGAL_DEMO_ARCHIVE})
  message(FATAL_ERROR "NONLOCAL_BUILD_DEMO_PLUGIN needs the CGAL demo sources: "
    "${NONLOCAL_CGAL_DEMO_ARCHIVE} not found (apt-get install libcgal-demo, "
    "or set NONLOCAL_CGAL_DEMO_ARCHIVE).")
endif()

set(_demo_root ${CMAKE_CURRENT_BINARY_DIR}/cgal_demo_src)
set(NONLOCAL_POLYHEDRON_DEMO_SOURCE_DIR ${_demo_root}/demo/Polyhedron)
if(NOT EXISTS ${NONLOCAL_POLYHEDRON_DEMO_SOURCE_DIR}/CMakeLists.txt)
  message(STATUS "Extracting ${NONLOCAL_CGAL_DEMO_ARCHIVE}")
  file(MAKE_DIRECTORY ${_demo_root})
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf ${NONLOCAL_CGAL_DEMO_ARCHIVE}
                          demo/Polyhedron
                  WORKING_DIRECTORY ${_demo_root} RESULT_VARIABLE _untar)
  if(NOT _untar EQUAL 0 OR NOT EXISTS ${NONLOCAL_POLYHEDRON_DEMO_SOURCE_DIR}/CMakeLists.txt)
    message(FATAL_ERROR "Could not extract demo/Polyhedron from ${NONLOCAL_CGAL_DEMO_ARCHIVE}")
  endif()
endif()

# CGAL 5.5's IO::write_XYZ(os, Point_set_3) reads the normal map even when the point set has
# none (its Point_set_processing_3_np_helper::has_normal_map() is always true) and crashes, so
# the demo's File > Save As .xyz crashes on any point set without normals, e.g. one read from
# a 3-column .xyz. Patch the demo's writer to write positions only in that case.
set(_ps_item_cpp ${NONLOCAL_POLYHEDRON_DEMO_SOURCE_DIR}/Scene_points_with_normal_item.cpp)
file(READ ${_ps_item_cpp} _ps_item_source)
set(_xyz_write_line "  return CGAL::IO::write_XYZ(stream, *(d->m_points));")
string(FIND "${_ps_item_source}" "CGAL_nonlocal_smoothing patch" _already_patched)
string(FIND "${_ps_item_source}" "${_xyz_write_line}" _xyz_write_at)
if(_already_patched EQUAL -1 AND NOT _xyz_write_at EQUAL -1)
  string(REPLACE "${_xyz_write_line}"
"  // CGAL_nonlocal_smoothing patch: CGAL 5.5's write_XYZ(Point_set_3) crashes without normals.
  if(!d->m_points->has_normal_map())
  {
    for(Point_set::const_iterator it = d->m_points->begin(); it != d->m_points->end(); ++it)
      stream << d->m_points->point(*it) << \"\\n\";
    return bool(stream);
  }
${_xyz_write_line}" _ps_item_source "${_ps_item_source}")
  file(WRITE ${_ps_item_cpp} "${_ps_item_source}")
  message(STATUS "Patched the demo's XYZ writer (${_ps_item_cpp})")
elseif(_already_patched EQUAL -1)
  message(WARNING "Could not patch the demo's XYZ writer: saving a point set without normals "
    "as .xyz may crash the demo")
endif()

find_package(CGAL REQUIRED COMPONENTS Qt5)
find_package(Qt5 REQUIRED COMPONENTS OpenGL Script Widgets)
if(NOT CGAL_Qt5_FOUND)
  message(FATAL_ERROR "The demo plugin needs CGAL's Qt5 support (apt-get install libcgal-qt5-dev)")
endif()

# The demo registers compilation tests when BUILD_TESTING is set; we do not
# want ~100 "compilation_of__*" tests in our ctest.
set(BUILD_TESTING OFF)
set(NONLOCAL_POLYHEDRON_DEMO_BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/Polyhedron)
add_subdirectory(${NONLOCAL_POLYHEDRON_DEMO_SOURCE_DIR} ${NONLOCAL_POLYHEDRON_DEMO_BINARY_DIR}
                 EXCLUDE_FROM_ALL)

# Our plugin goes next to the Polyhedron_3 executable: the demo loads every
# plugin found in its own directory at start-up.
qt5_wrap_ui(_nonlocal_ui Nonlocal_smoothing_plugin.ui)
add_library(nonlocal_smoothing_plugin MODULE
  Nonlocal_smoothing_plugin.cpp ${_nonlocal_ui})
set_target_properties(nonlocal_smoothing_plugin PROPERTIES
  AUTOMOC ON
  LIBRARY_OUTPUT_DIRECTORY ${NONLOCAL_POLYHEDRON_DEMO_BINARY_DIR})
target_include_directories(nonlocal_smoothing_plugin PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}
  ${NONLOCAL_POLYHEDRON_DEMO_SOURCE_DIR}
  ${NONLOCAL_POLYHEDRON_DEMO_SOURCE_DIR}/include)
# Same macros as the demo's own plugins are compiled with.
target_compile_definitions(nonlocal_smoothing_plugin PRIVATE
  QT_NO_KEYWORDS USE_FORWARD_DECL)
target_link_libraries(nonlocal_smoothing_plugin PRIVATE
  CGAL_nonlocal_smoothing
  demo_framework scene_points_with_normal_item scene_callback_signaler
  Qt5::OpenGL Qt5::Widgets Qt5::Script CGAL::CGAL_Qt5)

set(_nonlocal_demo_targets Polyhedron_3 xyz_plugin)
if(NONLOCAL_DEMO_PLY_PLUGIN)
  list(APPEND _nonlocal_demo_targets ply_plugin)
endif()
add_dependencies(nonlocal_smoothing_plugin ${_nonlocal_demo_targets})

# One target that builds everything needed to run the demo with our plugin.
add_custom_target(nonlocal_demo DEPENDS nonlocal_smoothing_plugin ${_nonlocal_demo_targets})

set(NONLOCAL_POLYHEDRON_DEMO_EXECUTABLE ${NONLOCAL_POLYHEDRON_DEMO_BINARY_DIR}/Polyhedron_3
  CACHE INTERNAL "The Polyhedron demo program built for the plugin")
