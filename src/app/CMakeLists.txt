# The graspack command: flags, help texts and printing; the work is in the
# libraries (src/experiment runs experiments).
add_executable(graspack main.cpp cmd_generate.cpp cmd_paper.cpp cmd_pack.cpp cmd_run.cpp cmd_validate.cpp cmd_render.cpp
               cmd_model.cpp cmd_grasp.cpp cmd_tidy.cpp cmd_regress.cpp cmd_merge.cpp cmd_compare.cpp checks.cpp)
target_include_directories(graspack PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspack PRIVATE graspack::experiment graspack::instances graspack::packing graspack::validation
                      graspack::vision graspack::grasp graspack::executor graspack::io opencv_imgcodecs CLI11::CLI11 TBB::tbb
                      nlohmann_json::nlohmann_json fmt::fmt Eigen3::Eigen opencv_core graspack_warnings)
set_target_properties(graspack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
