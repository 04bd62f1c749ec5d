# An outside project that uses the installed package through find_package(), as a user would.
cmake_minimum_required(VERSION 3.16)
project(nonlocal_install_check LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(CGAL_nonlocal_smoothing REQUIRED)
add_executable(use_installed_package use_installed_package.cpp)
target_link_libraries(use_installed_package PRIVATE CGAL_nonlocal_smoothing::CGAL_nonlocal_smoothing)
