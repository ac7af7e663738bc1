# A project of someone else's that uses graspack as a library, as
# docs/library.md shows, built by a ctest against the installed tree.
cmake_minimum_required(VERSION 3.25)
project(graspack_consumer LANGUAGES CXX)
find_package(graspack 0.1 REQUIRED)
add_executable(pack_and_check main.cpp)
target_link_libraries(pack_and_check PRIVATE graspack::instances graspack::packing graspack::validation)
