# The module's tests, with pytest on the module of the build tree. pytest exits with 5 when it
# collected no test, which CTest counts as a failure like any non-zero exit code.
set(_env "PYTHONPATH=${NONLOCAL_PYTHON_DIR}" "PYTHONDONTWRITEBYTECODE=1")
set(_args -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
if(NONLOCAL_BUILD_TOOLS)
  list(APPEND _env "NONLOCAL_SMOOTH_TOOL=$<TARGET_FILE:nonlocal_smooth>")
else()
  list(APPEND _args --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_same_as_tool.py)
endif()
add_test(NAME python_module COMMAND ${Python_EXECUTABLE} ${_args})
set_tests_properties(python_module PROPERTIES ENVIRONMENT "${_env}")

# The documented example, on the repository's noisy fandisk (matplotlib draws its slab).
add_test(NAME python_example_smooth_ply
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/examples/smooth_ply.py
                 ${PROJECT_SOURCE_DIR}/examples/data/noisy_fandisk_3k.ply
                 ${CMAKE_CURRENT_BINARY_DIR}/smooth_ply_out.xyz ${CMAKE_CURRENT_BINARY_DIR}/smooth_ply_slab.png)
set_tests_properties(python_example_smooth_ply PROPERTIES ENVIRONMENT "${_env}")
