# The Python module graspack (pybind11): build/<preset>/python/graspack/ holds
# _graspack*.so and the package's __init__.py; PYTHONPATH=build/<preset>/python.
pybind11_add_module(_graspack MODULE NO_EXTRAS graspack_module.cpp extensions.cpp)
target_link_libraries(_graspack PRIVATE graspack::experiment graspack::packing graspack::validation graspack::vision
                      graspack::grasp graspack::instances graspack::io fmt::fmt opencv_core graspack_warnings)
set(_pkg ${CMAKE_CURRENT_BINARY_DIR}/graspack)
set_target_properties(_graspack PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_pkg})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/graspack/__init__.py ${_pkg}/__init__.py COPYONLY)
