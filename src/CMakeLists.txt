# One folder per module, each a library target with a small public header set
# under include/graspack/<module>/.
# Each module is installed with its headers and exported as graspack::<module>,
# one export file per module, so find_package(graspack COMPONENTS ...) loads
# only the modules asked for and the packages they need (see the end of this
# file and cmake/graspackConfig.cmake.in).
include(GNUInstallDirs)
set(GRASPACK_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/graspack)
set_property(GLOBAL PROPERTY GRASPACK_COMPONENTS "")

# The package behind each dependency target, as find_dependency's arguments
# ('|' between them): a consumer of an installed module finds exactly these.
function(graspack_package_of target out)
  set(map "fmt::fmt=fmt" "CSV::csv=CSV" "glpk::glpk=glpk" "Boost::headers=Boost" "Eigen3::Eigen=Eigen3|NO_MODULE"
          "opencv_core=OpenCV|COMPONENTS|core" "opencv_imgproc=OpenCV|COMPONENTS|imgproc"
          "opencv_imgcodecs=OpenCV|COMPONENTS|imgcodecs" "opencv_calib3d=OpenCV|COMPONENTS|calib3d" "nlohmann_json::nlohmann_json=nlohmann_json" "Ceres::ceres=Ceres"
          "CGAL::CGAL=CGAL" "TBB::tbb=TBB" "tomlplusplus::tomlplusplus=tomlplusplus" "CLI11::CLI11=CLI11")
  set(${out} "" PARENT_SCOPE)
  foreach(entry IN LISTS map)
    string(REPLACE "=" ";" pair "${entry}")
    list(GET pair 0 t)
    list(GET pair 1 package)
    if(t STREQUAL target)
      set(${out} "${package}" PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

# Installs and exports a module's target as component NAME and records what
# it needs: the graspack modules among DEPS and the packages of the others.
function(graspack_export name target)
  install(TARGETS ${target} EXPORT graspack-${name} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT graspack-${name} NAMESPACE graspack:: DESTINATION ${GRASPACK_CONFIG_DIR}
          FILE graspack-${name}-targets.cmake)
  set(modules "")
  set(packages "")
  foreach(dep IN LISTS ARGN)
    if(dep MATCHES "^graspack::(.+)$")
      list(APPEND modules ${CMAKE_MATCH_1})
    else()
      graspack_package_of("${dep}" package)
      if(package)
        list(APPEND packages "${package}")
      endif()
    endif()
  endforeach()
  list(REMOVE_DUPLICATES modules)
  list(REMOVE_DUPLICATES packages)
  set_property(GLOBAL APPEND PROPERTY GRASPACK_COMPONENTS ${name})
  set_property(GLOBAL PROPERTY GRASPACK_COMPONENT_${name}_MODULES "${modules}")
  set_property(GLOBAL PROPERTY GRASPACK_COMPONENT_${name}_PACKAGES "${packages}")
endfunction()

function(graspack_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(graspack_${name} ${M_SOURCES})
  add_library(graspack::${name} ALIAS graspack_${name})
  set_target_properties(graspack_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(graspack_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(graspack_${name} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS} $<BUILD_INTERFACE:graspack_warnings>)
  # The headers are C++20: consumers get it with the target.
  target_compile_features(graspack_${name} PUBLIC cxx_std_20)
  # Static libraries carry their private dependencies to the link: the
  # component needs both.
  graspack_export(${name} graspack_${name} ${M_DEPS} ${M_PRIVATE_DEPS})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${name}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# core: the value types and generators every module shares (the gripper, the
# portable PRNGs); headers only, so it sits below everything.
add_library(graspack_core INTERFACE)
add_library(graspack::core ALIAS graspack_core)
set_target_properties(graspack_core PROPERTIES EXPORT_NAME core)
target_compile_features(graspack_core INTERFACE cxx_std_20)
target_include_directories(graspack_core INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
graspack_export(core graspack_core)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/core/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

graspack_module(io
  SOURCES io/src/error.cpp io/src/text.cpp io/src/read.cpp io/src/atomic_file.cpp io/src/csv.cpp io/src/journal.cpp io/src/units.cpp
          io/src/process.cpp
  DEPS fmt::fmt
  PRIVATE_DEPS CSV::csv)
# analysis: the statistics (Wilcoxon, Holm, t and bootstrap intervals) and
# the paired comparison of a results CSV's levels; on CSVs alone.
graspack_module(analysis
  SOURCES analysis/src/statistics.cpp analysis/src/compare.cpp
  DEPS graspack::core graspack::io
  PRIVATE_DEPS fmt::fmt Boost::headers)
graspack_module(instances
  SOURCES instances/src/problem.cpp instances/src/br_generator.cpp instances/src/thpack.cpp
          instances/src/stream.cpp
  DEPS graspack::core graspack::io)
graspack_module(packing
  SOURCES packing/src/free_region_packer.cpp packing/src/maxrects.cpp packing/src/skyline.cpp
          packing/src/guillotine.cpp packing/src/shelf.cpp packing/src/registry.cpp packing/src/online_packer.cpp packing/src/zone_packer.cpp packing/src/layout_io.cpp
          packing/src/global_best_fit.cpp packing/src/knapsack_bound.cpp packing/src/lookahead.cpp packing/src/objective.cpp packing/src/zone_bound.cpp packing/src/exact_layout.cpp
  DEPS graspack::core graspack::io
  PRIVATE_DEPS glpk::glpk)
graspack_module(vision
  SOURCES vision/src/camera.cpp vision/src/shapes.cpp vision/src/families.cpp vision/src/outline_geometry.cpp vision/src/scene.cpp vision/src/modeller.cpp vision/src/table_model.cpp vision/src/table_region.cpp vision/src/table_finder.cpp vision/src/thin_parts.cpp vision/src/dim_objects.cpp vision/src/side_faces.cpp vision/src/raised_tops.cpp vision/src/outline_confidence.cpp vision/src/sensor_noise.cpp vision/src/model_accuracy.cpp
          vision/src/outline_io.cpp vision/src/image_io.cpp vision/src/draw.cpp vision/src/calibration.cpp
  DEPS Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs graspack::core graspack::io
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_calib3d)
# photoreal: the povray engine (POV-Ray run as a child process, renders
# cached by scene key) beside vision's synthetic one.
graspack_module(photoreal
  SOURCES photoreal/src/canvas.cpp photoreal/src/pov_source.cpp photoreal/src/povray_render.cpp
  DEPS graspack::vision graspack::io
  PRIVATE_DEPS fmt::fmt opencv_imgproc)
graspack_module(grasp
  SOURCES grasp/src/registry.cpp grasp/src/planner.cpp grasp/src/evaluate.cpp grasp/src/draw.cpp grasp/src/box_planner.cpp
          grasp/src/antipodal_planner.cpp grasp/src/fitted_outline.cpp grasp/src/oracle.cpp grasp/src/exact_region.cpp
  DEPS graspack::core graspack::vision
  PRIVATE_DEPS Ceres::ceres CGAL::CGAL)

# CGAL stays behind validation/src/validator.cpp and grasp/src/exact_region.cpp (its headers cost ~30 s and
# 1.2 GB per translation unit); everything else sees a plain header.
graspack_module(validation
  SOURCES validation/src/validator.cpp validation/src/packing_adapter.cpp
  DEPS graspack::packing
  PRIVATE_DEPS CGAL::CGAL)
# GCC 12 with the sanitizers reports a false maybe-uninitialized inside CGAL's
# filtered predicates (std::pair<Line_2, bool>); it must not fail -Werror builds.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(validation/src/validator.cpp grasp/src/exact_region.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
# No fuzz target reaches CGAL (the readers only parse), so in the fuzz build its
# two units go without instrumentation: about a quarter of the compile time
# (64 s against 227 s for exact_region.cpp), the fuzzers see the same code.
if(GRASPACK_FUZZ)
  set_source_files_properties(validation/src/validator.cpp grasp/src/exact_region.cpp PROPERTIES COMPILE_OPTIONS
                              "-fno-sanitize=all;-O1;-g0")
endif()
graspack_module(executor
  SOURCES executor/src/tidy.cpp executor/src/tray_check.cpp executor/src/errors.cpp executor/src/random_table.cpp executor/src/observe.cpp
  DEPS graspack::grasp graspack::validation graspack::vision graspack::packing)

# plugin: what a plugin of one's own includes (graspack/plugin/plugin.hpp:
# the host's registries and the ABI stamp, which loading checks: a plugin
# built against another graspack or compiler is refused). Headers only.
string(REGEX MATCH "^[0-9]+" GRASPACK_COMPILER_MAJOR "${CMAKE_CXX_COMPILER_VERSION}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/plugin_abi.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated_public/graspack/plugin/plugin_abi.hpp @ONLY)
add_library(graspack_plugin INTERFACE)
add_library(graspack::plugin ALIAS graspack_plugin)
set_target_properties(graspack_plugin PROPERTIES EXPORT_NAME plugin)
target_include_directories(graspack_plugin INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/plugin/include>
                           $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated_public> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(graspack_plugin INTERFACE graspack::packing)
graspack_export(plugin graspack_plugin graspack::packing)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/plugin/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated_public/graspack/plugin/plugin_abi.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/graspack/plugin)

set(_bi ${CMAKE_CURRENT_BINARY_DIR}/generated/graspack_buildinfo.hpp)
add_custom_target(graspack_buildinfo
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${_bi} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -P ${PROJECT_SOURCE_DIR}/cmake/write_buildinfo.cmake
  BYPRODUCTS ${_bi} COMMENT "" VERBATIM)
# runner: what every experiment kind runs on: the kinds' keys (flags and
# file keys in one list), the cell planner and its journalled parallel
# runner, shards, CSV schemas, metadata sidecars, build information and
# plugin loading.
graspack_module(runner
  SOURCES runner/src/keys.cpp runner/src/options.cpp runner/src/cells.cpp runner/src/metadata.cpp runner/src/buildinfo.cpp
          runner/src/plugins.cpp
  DEPS graspack::io graspack::instances graspack::packing
  PRIVATE_DEPS graspack::grasp graspack::validation graspack::plugin TBB::tbb nlohmann_json::nlohmann_json fmt::fmt
               ${CMAKE_DL_LIBS})
target_include_directories(graspack_runner PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(graspack_runner graspack_buildinfo)
# experiment: the experiment kinds (pack, grasp, tidy, model: each its keys,
# reader, cells, outputs and summaries), reading experiment files (TOML), the
# paper's experiments, the regression instances and the registries' listing.
graspack_module(experiment
  SOURCES experiment/src/definition.cpp experiment/src/run.cpp experiment/src/listing.cpp
          experiment/src/pack_sweep.cpp experiment/src/pack_schema.cpp experiment/src/pack_tables.cpp experiment/src/pack_keys.cpp
          experiment/src/grasp_sweep.cpp experiment/src/grasp_keys.cpp experiment/src/grasp_photo.cpp
          experiment/src/tidy_sweep.cpp experiment/src/tidy_keys.cpp experiment/src/model_sweep.cpp experiment/src/model_keys.cpp
          experiment/src/paper.cpp experiment/src/paper_summary.cpp experiment/src/regression.cpp
  DEPS graspack::runner graspack::analysis graspack::instances graspack::packing graspack::validation graspack::vision
       graspack::grasp graspack::executor graspack::io graspack::photoreal
  PRIVATE_DEPS tomlplusplus::tomlplusplus TBB::tbb nlohmann_json::nlohmann_json fmt::fmt opencv_imgcodecs Eigen3::Eigen)

if(GRASPACK_BUILD_CLI AND NOT GRASPACK_FUZZ)
  add_subdirectory(app)
endif()

# find_package(graspack [COMPONENTS ...]): per component, the modules it
# needs and the packages they carry, written into the config file.
get_property(_components GLOBAL PROPERTY GRASPACK_COMPONENTS)
set(GRASPACK_COMPONENT_TABLE "set(_graspack_all \"${_components}\")")
foreach(c IN LISTS _components)
  get_property(_m GLOBAL PROPERTY GRASPACK_COMPONENT_${c}_MODULES)
  get_property(_p GLOBAL PROPERTY GRASPACK_COMPONENT_${c}_PACKAGES)
  string(APPEND GRASPACK_COMPONENT_TABLE "\nset(_graspack_modules_${c} \"${_m}\")\nset(_graspack_packages_${c} \"${_p}\")")
endforeach()
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/graspackConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/graspackConfig.cmake INSTALL_DESTINATION ${GRASPACK_CONFIG_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/graspackConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/graspackConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/graspackConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindCSV.cmake ${PROJECT_SOURCE_DIR}/cmake/Findglpk.cmake
        DESTINATION ${GRASPACK_CONFIG_DIR})
