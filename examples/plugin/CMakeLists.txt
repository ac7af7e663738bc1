# A plugin of one's own, built against an installed graspack:
#   cmake -S examples/plugin -B build/plugin -DCMAKE_PREFIX_PATH=/opt/graspack
#   cmake --build build/plugin
#   graspack --plugin build/plugin/libcontact.so run examples/plugin/contact.toml
cmake_minimum_required(VERSION 3.25)
project(contact_plugin LANGUAGES CXX)
find_package(graspack 0.1 REQUIRED)
add_library(contact MODULE contact.cpp)
target_link_libraries(contact PRIVATE graspack::plugin graspack::packing)
