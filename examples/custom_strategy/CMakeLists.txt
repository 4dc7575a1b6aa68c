# A strategy of your own against an installed hunt: configure with
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/hunt/is/installed
cmake_minimum_required(VERSION 3.25)
project(custom_strategy LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(hunt CONFIG REQUIRED)

# The plugin: libchase.so, loaded by `hunt --plugin build/libchase.so ...`.
add_library(chase MODULE chase.cpp)
target_link_libraries(chase PRIVATE hunt::hunt)

# A program of its own with the same strategy linked in: runs a world, or a sweep through the
# library's sweep API.
add_executable(custom main.cpp chase.cpp)
target_link_libraries(custom PRIVATE hunt::hunt)
