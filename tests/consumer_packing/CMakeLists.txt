# A project that wants the delivery planner only: find_package asks for the
# packing component, and builds with neither OpenCV, Ceres nor CGAL found
# (tests/cli_install.sh disables them) or on its include path.
cmake_minimum_required(VERSION 3.25)
project(graspack_packing_consumer LANGUAGES CXX)
find_package(graspack 0.1 REQUIRED COMPONENTS packing)
add_executable(pack_only main.cpp)
target_link_libraries(pack_only PRIVATE graspack::packing)
