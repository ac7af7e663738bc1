configure_file(buildinfo.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/graspack_buildinfo.hpp @ONLY)
add_executable(graspack main.cpp options.cpp buildinfo.cpp cmd_generate.cpp cmd_paper.cpp cmd_pack.cpp pack_sweep.cpp)
target_include_directories(graspack PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspack PRIVATE graspack::instances graspack::packing graspack::io CLI11::CLI11 TBB::tbb fmt::fmt
                      Eigen3::Eigen Ceres::ceres CGAL::CGAL opencv_core graspack_warnings)
set_target_properties(graspack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
