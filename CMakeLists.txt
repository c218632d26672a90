cmake_minimum_required(VERSION 3.25)
project(cecbs VERSION 0.1.0 LANGUAGES CXX)

# Continuous-Environment Conflict-Based Search (Janovska & Surynek).
# Modules, with dependencies flowing one way:
#   core <- collision <- lowlevel, smoothing <- highlevel <- tools
# and, inside core/, two libraries of their own: core <- free_space (shortest paths,
# reachability, the lower bound; read by lowlevel and above) <- formats (every reader
# and writer; read by highlevel and above).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(CECBS_BUILD_TESTS "Build the Catch2 test suite" ON)
option(CECBS_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets for the readers (test/fuzz): clang only; implies CECBS_SANITIZE.
option(CECBS_FUZZ "Build the libFuzzer targets (clang, with the sanitizers)" OFF)
if(CECBS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CECBS_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(CECBS_SANITIZE ON CACHE BOOL "Build with -fsanitize=address,undefined" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(CecbsWarnings)

# Never -march=native: libfcl.so is built for the baseline ISA, and mixing Eigen
# alignment settings across that boundary is a known source of crashes.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nanoflann REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)
# OMPL (Debian's libompl-dev): its Dubins and Reeds-Shepp state spaces give the shortest curves of a
# car (cecbs_free_space's car_curve), private to that module. Its package sets variables, not a
# target; cecbs_ompl_target (cmake/CecbsOmpl.cmake) wraps them, here and in the package config.
find_package(ompl 1.5 REQUIRED)
include(CecbsOmpl)
cecbs_ompl_target()
# libyaml (Debian's libyaml-dev) is private to cecbs_formats: its event parser checks every YAML
# text before yaml-cpp reads it and reads solution files, both in time and memory linear in the text.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBYAML REQUIRED IMPORTED_TARGET yaml-0.1)

# The Python module `cecbs` (tools/python): built when pybind11 and Python's development files
# are found. Not with the sanitizers: an ASan-instrumented extension loads into python only with
# LD_PRELOAD=libasan.so, which neither its tests nor its users set.
option(CECBS_PYTHON "Build the Python module when pybind11 is found" ON)
if(CECBS_PYTHON AND NOT CECBS_SANITIZE)
  # Debian's python3-numpy, python3-matplotlib and python3-pytest serve /usr/bin/python3; another
  # python3 earlier on PATH (pyenv, a virtualenv) would get a module it cannot use with them.
  # -DPython3_EXECUTABLE=... picks another interpreter.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
endif()
if(pybind11_FOUND)
  message(STATUS "Python module: for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
elseif(CECBS_PYTHON AND NOT CECBS_SANITIZE)
  message(STATUS "Python module: not built (needs pybind11-dev and python3-dev)")
endif()

if(CECBS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(collision)
add_subdirectory(smoothing)
add_subdirectory(lowlevel)
add_subdirectory(highlevel)
add_subdirectory(tools)
include(CecbsPackage)

if(CECBS_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(test)
endif()
