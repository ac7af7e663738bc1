cmake_minimum_required(VERSION 3.25)
project(graspack VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Offline benchmark for vision-based grasp and delivery planning")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRASPACK_WERROR "Treat compiler warnings as errors" OFF)
option(GRASPACK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Tests and benchmarks are graspack's own business: off when graspack is a
# subproject of another (add_subdirectory, FetchContent).
option(GRASPACK_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(GRASPACK_BUILD_BENCH "Build the Google Benchmark targets" ${PROJECT_IS_TOP_LEVEL})
option(GRASPACK_FUZZ "Build the libraries and the libFuzzer targets of the input readers only (clang)" OFF)
option(GRASPACK_PYTHON "Build the Python module (pybind11; off when pybind11 or Python's headers are missing)" ON)
option(GRASPACK_BUILD_CLI "Build the graspack command (off: only the libraries, e.g. inside another project)" ON)
if(NOT GRASPACK_BUILD_CLI)
  set(GRASPACK_BUILD_TESTS OFF)
  set(GRASPACK_BUILD_BENCH OFF)
endif()

# Warnings apply to graspack's own targets only (not to the dependencies' headers).
add_library(graspack_warnings INTERFACE)
target_compile_options(graspack_warnings INTERFACE -Wall -Wextra -Wshadow -Wpedantic
                       $<$<BOOL:${GRASPACK_WERROR}>:-Werror>)
if(GRASPACK_SANITIZE)
  # vptr is off: CGAL's arrangement iterators downcast face handles between
  # their base and derived face types (Arrangement_2_iterators.h), which the
  # vptr check reports although the objects are used correctly.
  # -g1 (line tables, after RelWithDebInfo's -g): enough for the sanitizers'
  # stack traces, and it cuts the CGAL units' compile time by a fifth and their
  # memory from 3.3 to 2.2 GB each, which matters on a 2-core CI machine.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g1)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

if(GRASPACK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRASPACK_FUZZ needs clang (libFuzzer): use the fuzz preset")
  endif()
  # Every library the readers live in gets coverage feedback and the sanitizers;
  # the fuzz targets link libFuzzer's main. -g1 as in the sanitizer build:
  # line tables are all a finding's stack trace needs.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
  set(GRASPACK_BUILD_TESTS OFF)
  set(GRASPACK_BUILD_BENCH OFF)
endif()

# Every dependency comes from Debian's packages; the README says what each is for.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL 5.5 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(tomlplusplus 3.3 REQUIRED)
if(GRASPACK_BUILD_CLI)
  find_package(CLI11 2.1 REQUIRED)
endif()
find_package(fmt 9 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(TBB REQUIRED)
find_package(Boost 1.74 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(CSV REQUIRED)
find_package(glpk REQUIRED)

find_package(Git QUIET)

add_subdirectory(src)
if(GRASPACK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The Python module, for the first interpreter on PATH that has numpy
# (-DPython3_EXECUTABLE=... chooses one). A pyenv python3 first on PATH often
# lacks it; then the system's python3 is tried, where Debian's
# python3-numpy and python3-pytest are. Not in the sanitizer and fuzz
# builds: an instrumented module needs the sanitizer runtime preloaded into
# the interpreter.
if(GRASPACK_PYTHON AND NOT GRASPACK_SANITIZE AND NOT GRASPACK_FUZZ AND GRASPACK_BUILD_CLI)
  set(_graspack_chosen_python ${Python3_EXECUTABLE})
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  if(NOT Python3_FOUND AND NOT _graspack_chosen_python)
    unset(_Python3_EXECUTABLE CACHE)
    unset(_Python3_INCLUDE_DIR CACHE)
    unset(_Python3_NumPy_INCLUDE_DIR CACHE)
    find_program(GRASPACK_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
    if(GRASPACK_SYSTEM_PYTHON)
      set(Python3_EXECUTABLE ${GRASPACK_SYSTEM_PYTHON})
      find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
    endif()
  endif()
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.10 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
    set(GRASPACK_HAVE_PYTHON ON)
  else()
    message(STATUS "graspack: Python module off (pybind11-dev, python3-dev or python3-numpy missing)")
  endif()
endif()

if(GRASPACK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  add_subdirectory(tests)
endif()
if(GRASPACK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

