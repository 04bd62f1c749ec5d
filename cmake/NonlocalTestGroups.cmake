# Test programs that hold several unit tests.
#
#   nonlocal_add_test_group(<executable> TESTS <test>... [LIBRARIES <library>...] [PREFIX <prefix>]
#                           [COMPILED_PIPELINES])
#
# Each <test>.cpp of the current source directory stays a program of its own (its int main(), its
# file-scope helpers), and each stays a CTest test of its name (<prefix><test>): `<executable>
# <test>` runs that test's main() alone in its process, as its own program did. One translation unit compiles them
# all, each in a namespace of its name, so that CGAL's, Eigen's and the package's headers are parsed
# once and the templates the tests share are instantiated once, not once per test (the six tests
# of the public function compile in 42 s of CPU together, test_nonlocal_smoothing.cpp alone in 38 s).
#
# The generated translation unit includes every header the tests include first, at file scope
# (guarded by __has_include, for the headers a test includes on some platforms only); the tests'
# own #include lines then find their headers already included. With COMPILED_PIPELINES, for tests of
# the public functions, the prologue ends with the declarations of the pipelines that the program
# takes from nonlocal_compiled_pipelines (cmake/NonlocalCompiledPipelines.cmake).
set(_nonlocal_test_group_template ${CMAKE_CURRENT_LIST_DIR}/nonlocal_test_group.cpp.in)

function(nonlocal_add_test_group executable)
  cmake_parse_arguments(PARSE_ARGV 1 _arg "COMPILED_PIPELINES" "PREFIX" "TESTS;LIBRARIES")
  set(_includes)
  set(_bodies "")
  set(_entries "")
  foreach(_test ${_arg_TESTS})
    set(_source ${CMAKE_CURRENT_SOURCE_DIR}/${_test}.cpp)
    file(STRINGS ${_source} _lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    foreach(_line ${_lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*([<\"][^>\"]+[>\"]).*$" "\\1" _header "${_line}")
      list(APPEND _includes "${_header}")
    endforeach()
    string(APPEND _bodies "namespace ${_test} {\n#include \"${_source}\"\n} // namespace ${_test}\n\n")
    string(APPEND _entries "    {\"${_test}\", &${_test}::main},\n")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_source})
  endforeach()
  list(REMOVE_DUPLICATES _includes)
  list(JOIN _arg_TESTS " " _names)
  set(_prologue "")
  foreach(_header ${_includes})
    string(APPEND _prologue "#if __has_include(${_header})\n#include ${_header}\n#endif\n")
  endforeach()

  if(_arg_COMPILED_PIPELINES)
    string(APPEND _prologue "#include <CGAL/Nonlocal_smoothing/support/compiled_pipelines.h>\n")
  endif()
  set(NONLOCAL_GROUP_TESTS "${_names}")
  set(NONLOCAL_GROUP_EXECUTABLE ${executable})
  set(NONLOCAL_GROUP_PROLOGUE "${_prologue}")
  set(NONLOCAL_GROUP_BODIES "${_bodies}")
  set(NONLOCAL_GROUP_ENTRIES "${_entries}")
  # configure_file() rewrites the file only when it changes: no rebuild at every configure.
  set(_generated ${CMAKE_CURRENT_BINARY_DIR}/${executable}.cpp)
  configure_file(${_nonlocal_test_group_template} ${_generated} @ONLY)

  add_executable(${executable} ${_generated})
  target_link_libraries(${executable} PRIVATE CGAL_nonlocal_smoothing ${_arg_LIBRARIES})
  target_include_directories(${executable} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(_arg_COMPILED_PIPELINES)
    nonlocal_use_compiled_pipelines(${executable})
  endif()
  foreach(_test ${_arg_TESTS})
    add_test(NAME ${_arg_PREFIX}${_test} COMMAND ${executable} ${_test})
  endforeach()
endfunction()
