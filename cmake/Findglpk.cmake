# Findglpk: the GNU Linear Programming Kit (Debian's libglpk-dev), the
# integer-program solver behind packing::knapsack_bound. GLPK ships no CMake
# package, so this module finds its header and library and defines the
# imported target glpk::glpk. (Lower case: CGAL puts its own FindGLPK,
# which defines no target, on the module path.)
find_path(graspack_GLPK_INCLUDE_DIR NAMES glpk.h)
find_library(graspack_GLPK_LIBRARY NAMES glpk)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(glpk REQUIRED_VARS graspack_GLPK_LIBRARY graspack_GLPK_INCLUDE_DIR)
if(glpk_FOUND AND NOT TARGET glpk::glpk)
  add_library(glpk::glpk UNKNOWN IMPORTED)
  set_target_properties(glpk::glpk PROPERTIES IMPORTED_LOCATION "${graspack_GLPK_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${graspack_GLPK_INCLUDE_DIR}")
endif()
mark_as_advanced(graspack_GLPK_INCLUDE_DIR graspack_GLPK_LIBRARY)
