# The Python module graspack (pybind11): build/<preset>/python/graspack/ holds
# _graspack*.so and the package's __init__.py; PYTHONPATH=build/<preset>/python.
pybind11_add_module(_graspack MODULE NO_EXTRAS graspack_module.cpp extensions.cpp)
target_link_libraries(_graspack PRIVATE graspack::experiment graspack::packing graspack::validation graspack::vision
                      graspack::grasp graspack::instances graspack::io graspack::photoreal fmt::fmt opencv_core graspack_warnings)
set(_pkg ${CMAKE_CURRENT_BINARY_DIR}/graspack)
set_target_properties(_graspack PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_pkg})
# The pure-Python part, its type stubs and the PEP 561 marker, beside the module.
set(GRASPACK_PYTHON_FILES __init__.py _types.py _graspack.pyi py.typed)
foreach(f IN LISTS GRASPACK_PYTHON_FILES)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/graspack/${f} ${_pkg}/${f} COPYONLY)
endforeach()

# cmake --install puts the package where the interpreter it was built for
# looks under a prefix (PREFIX/lib/python3.X/site-packages; Debian's
# /usr/local uses dist-packages, so give GRASPACK_PYTHON_INSTALL_DIR there).
if(NOT GRASPACK_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
                  "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '', 'base': ''}).lstrip('/'))"
                  OUTPUT_VARIABLE _site OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(GRASPACK_PYTHON_INSTALL_DIR ${_site} CACHE PATH "Where cmake --install puts the Python package graspack, relative to the prefix")
endif()
install(TARGETS _graspack LIBRARY DESTINATION ${GRASPACK_PYTHON_INSTALL_DIR}/graspack)
list(TRANSFORM GRASPACK_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/graspack/ OUTPUT_VARIABLE _files)
install(FILES ${_files} DESTINATION ${GRASPACK_PYTHON_INSTALL_DIR}/graspack)
