# A project outside pendular that uses the installed libraries (tests/install/installAndUse.sh).
cmake_minimum_required(VERSION 3.20)
project(pendularDownstream LANGUAGES CXX)
find_package(pendular 0.1 REQUIRED)
add_executable(downstream downstream.cpp)
target_link_libraries(downstream PRIVATE pendular::pendular pendular::pendularIO)
