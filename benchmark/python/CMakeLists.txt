# The Python module's overhead against the C++ call (binding_overhead.py). The C++ side is not
# part of the default build, to keep CI short:
#   cmake --build BUILD --target nonlocal_cpp_call_time
add_executable(nonlocal_cpp_call_time EXCLUDE_FROM_ALL cpp_call_time.cpp)
target_link_libraries(nonlocal_cpp_call_time PRIVATE CGAL_nonlocal_smoothing)
