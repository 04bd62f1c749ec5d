# The Python module cgal_nonlocal_smoothing (pybind11): smooth() on NumPy arrays.
# The package is assembled in <build>/python, importable from there with PYTHONPATH, and installed
# into NONLOCAL_PYTHON_INSTALL_DIR under the prefix.

set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

# For the install check of test/.
set(NONLOCAL_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "The Python the module is built for")
set(NONLOCAL_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(_package_dir ${NONLOCAL_PYTHON_DIR}/cgal_nonlocal_smoothing)
set(NONLOCAL_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
  CACHE STRING "Where the Python package is installed, relative to the prefix")

# NO_EXTRAS: no link-time optimisation, which would double the link time of the CGAL code.
pybind11_add_module(nonlocal_smoothing_python MODULE NO_EXTRAS
  src/module.cpp
  src/smooth_sequential.cpp
  src/smooth_parallel.cpp
  src/tiles.cpp
  src/command_line_binding.cpp
  src/tool_smoothing.cpp)
set_target_properties(nonlocal_smoothing_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${_package_dir})
# smooth_tiled() reads and writes its files through the IO library (CGAL's PLY reader and writer),
# and `python3 -m cgal_nonlocal_smoothing` is the tool's command line (nonlocal_command_line, which
# links the IO library and the options' parser), on the module's smoothing (tool_smoothing.cpp).
target_link_libraries(nonlocal_smoothing_python PRIVATE CGAL_nonlocal_smoothing nonlocal_command_line)
target_compile_definitions(nonlocal_smoothing_python PRIVATE NONLOCAL_SMOOTHING_VERSION="${PROJECT_VERSION}")

# Its own precompiled headers: the module is compiled position-independent, with hidden symbols.
nonlocal_precompile_headers(nonlocal_smoothing_python EXTRA <pybind11/pybind11.h> <pybind11/numpy.h> <pybind11/stl.h>)
nonlocal_use_compiled_pipelines(nonlocal_smoothing_python)

set(_python_files __init__.py __init__.pyi __main__.py _command_line.py _core.pyi _open3d.py py.typed tiled.py)
foreach(_file ${_python_files})
  configure_file(cgal_nonlocal_smoothing/${_file} ${_package_dir}/${_file} COPYONLY)
  list(APPEND _installed_files cgal_nonlocal_smoothing/${_file})
endforeach()
install(TARGETS nonlocal_smoothing_python LIBRARY DESTINATION ${NONLOCAL_PYTHON_INSTALL_DIR}/cgal_nonlocal_smoothing)
install(FILES ${_installed_files} DESTINATION ${NONLOCAL_PYTHON_INSTALL_DIR}/cgal_nonlocal_smoothing)

if(NONLOCAL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
