set(_bi ${CMAKE_CURRENT_BINARY_DIR}/generated/graspack_buildinfo.hpp)
add_custom_target(graspack_buildinfo
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${_bi} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -P ${PROJECT_SOURCE_DIR}/cmake/write_buildinfo.cmake
  BYPRODUCTS ${_bi} COMMENT "" VERBATIM)
# Experiment files and option parsing: a library of their own, so the fuzz
# targets can reach the reader without the whole application.
add_library(graspack_experiment experiment.cpp options.cpp)
target_include_directories(graspack_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspack_experiment PUBLIC graspack::instances graspack::packing graspack::io
                      PRIVATE tomlplusplus::tomlplusplus fmt::fmt graspack_warnings)
if(GRASPACK_FUZZ)
  return()
endif()

add_executable(graspack main.cpp metadata.cpp buildinfo.cpp cmd_generate.cpp cmd_paper.cpp cmd_pack.cpp pack_sweep.cpp cmd_run.cpp cmd_validate.cpp cmd_render.cpp cmd_model.cpp cmd_grasp.cpp cmd_tidy.cpp cmd_regress.cpp cmd_merge.cpp cell_run.cpp png.cpp process.cpp)
target_include_directories(graspack PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspack PRIVATE graspack_experiment graspack::instances graspack::packing graspack::validation graspack::vision graspack::grasp graspack::executor opencv_imgcodecs graspack::io CLI11::CLI11 TBB::tbb tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt
                      Eigen3::Eigen opencv_core graspack_warnings)
add_dependencies(graspack graspack_buildinfo)
set_target_properties(graspack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
