# An objective of one's own, built against an installed graspack, two ways:
# a plugin for the installed command, and a program that is graspack with it.
#   cmake -S examples/plugin -B build/plugin -DCMAKE_PREFIX_PATH=/opt/graspack
#   cmake --build build/plugin
#   graspack --plugin build/plugin/libcontact.so run examples/plugin/contact.toml
#   build/plugin/my_graspack run examples/plugin/contact.toml
cmake_minimum_required(VERSION 3.25)
project(contact_plugin LANGUAGES CXX)
find_package(graspack 0.1 REQUIRED)
add_library(contact MODULE contact.cpp)
target_link_libraries(contact PRIVATE graspack::plugin graspack::packing)
add_executable(my_graspack my_graspack.cpp)
target_link_libraries(my_graspack PRIVATE graspack::cli graspack::packing)
