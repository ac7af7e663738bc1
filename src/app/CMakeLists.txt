# The graspack command: flags, help texts and printing; the work is in the
# libraries (src/experiment runs experiments). The command is a library too
# (graspack::cli, graspack/app/cli.hpp), so a program of one's own can
# register its algorithms and then run graspack's command line with them.
add_library(graspack_cli STATIC cli.cpp cmd_generate.cpp cmd_paper.cpp cmd_pack.cpp cmd_run.cpp cmd_validate.cpp cmd_render.cpp cmd_calibrate.cpp
            cmd_kind.cpp cmd_regress.cpp cmd_merge.cpp cmd_compare.cpp cmd_list.cpp checks.cpp key_options.cpp)
add_library(graspack::cli ALIAS graspack_cli)
set_target_properties(graspack_cli PROPERTIES EXPORT_NAME cli POSITION_INDEPENDENT_CODE ON)
target_include_directories(graspack_cli PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(_cli_private graspack::instances graspack::packing graspack::validation graspack::vision graspack::photoreal graspack::grasp graspack::executor
    graspack::io opencv_imgcodecs CLI11::CLI11 TBB::tbb nlohmann_json::nlohmann_json fmt::fmt Eigen3::Eigen opencv_core)
target_link_libraries(graspack_cli PUBLIC graspack::experiment PRIVATE ${_cli_private} $<BUILD_INTERFACE:graspack_warnings>)
graspack_export(cli graspack_cli graspack::experiment ${_cli_private})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_executable(graspack main.cpp)
target_link_libraries(graspack PRIVATE graspack::cli graspack_warnings)
set_target_properties(graspack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS graspack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
