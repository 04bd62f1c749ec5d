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
