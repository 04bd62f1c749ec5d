# The module's tests, with pytest on the module of the build tree. pytest exits with 5 when it
# collected no test, which CTest counts as a failure like any non-zero exit code.
set(_env "PYTHONPATH=${NONLOCAL_PYTHON_DIR}" "PYTHONDONTWRITEBYTECODE=1")
set(_args -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
          --ignore=${CMAKE_CURRENT_SOURCE_DIR}/packaging)
if(NONLOCAL_BUILD_TOOLS)
  list(APPEND _env "NONLOCAL_SMOOTH_TOOL=$<TARGET_FILE:nonlocal_smooth>")
else()
  list(APPEND _args --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_same_as_tool.py
                    --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_command_line.py)
endif()
add_test(NAME python_module COMMAND ${Python_EXECUTABLE} ${_args})
set_tests_properties(python_module PROPERTIES ENVIRONMENT "${_env}" COST 75)

# The documented example, on the repository's noisy fandisk (matplotlib draws its slab).
add_test(NAME python_example_smooth_ply
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/examples/smooth_ply.py
                 ${PROJECT_SOURCE_DIR}/examples/data/noisy_fandisk_3k.ply
                 ${CMAKE_CURRENT_BINARY_DIR}/smooth_ply_out.xyz ${CMAKE_CURRENT_BINARY_DIR}/smooth_ply_slab.png)
set_tests_properties(python_example_smooth_ply PROPERTIES ENVIRONMENT "${_env}")

# The Open3D example, on the same cloud; skipped where Open3D cannot be imported.
add_test(NAME python_example_open3d
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/examples/open3d_smooth.py
                 ${PROJECT_SOURCE_DIR}/examples/data/noisy_fandisk_3k.ply ${CMAKE_CURRENT_BINARY_DIR}/open3d_smooth_out.ply)
set_tests_properties(python_example_open3d PROPERTIES ENVIRONMENT "${_env}"
                     SKIP_REGULAR_EXPRESSION "No module named 'open3d'")

# The package as users install it: pip into a fresh virtual environment, then the wheel, from the
# source tree, offline. One build of the extension (Release, like the project's) for both: the pip
# test sets it up, the wheel test reuses it.
set(_packaging_env "NONLOCAL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "NONLOCAL_PYTHON_BUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging/build"
    "NONLOCAL_PACKAGING_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging" "PYTHONDONTWRITEBYTECODE=1")
set(_packaging_args -m pytest -q -p no:cacheprovider --rootdir=${CMAKE_CURRENT_SOURCE_DIR}/packaging)
add_test(NAME python_pip_install
         COMMAND ${Python_EXECUTABLE} ${_packaging_args} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_pip_install.py)
add_test(NAME python_wheel
         COMMAND ${Python_EXECUTABLE} ${_packaging_args} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_wheel.py)
set_tests_properties(python_pip_install python_wheel PROPERTIES ENVIRONMENT "${_packaging_env}" TIMEOUT 1200
                     LABELS python_packaging)
set_tests_properties(python_pip_install PROPERTIES FIXTURES_SETUP python_package_build)
# The pip test compiles the extension: the longest test by far. It starts first, with two compile
# jobs, and holds two of CTest's slots meanwhile (ctest -j2 then runs nothing beside it).
set_tests_properties(python_pip_install PROPERTIES COST 10000 PROCESSORS 2)
set_property(TEST python_pip_install APPEND PROPERTY ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2")
set_tests_properties(python_wheel PROPERTIES FIXTURES_REQUIRED python_package_build)
