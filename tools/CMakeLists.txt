# cecbs_tools: the subcommands of the command-line program (as functions tests can
# call), pictures of plans, and batch running. The `cecbs` program is a thin main.
file(GLOB tools_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# Video frames are drawn with cairo (Debian: libcairo2-dev). Without it the
# program still builds, and --video says that this build lacks it.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(CAIRO IMPORTED_TARGET cairo)
endif()
if(CAIRO_FOUND)
  set(CECBS_HAVE_CAIRO TRUE PARENT_SCOPE)  # for the package config (CecbsPackage.cmake)
else()
  set(CECBS_HAVE_CAIRO FALSE PARENT_SCOPE)
  message(STATUS "cairo not found: `--video` will report that this build has no video support")
  list(REMOVE_ITEM tools_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/video_frames.cpp)
endif()

cecbs_module(tools
  SOURCES ${tools_sources}
  PUBLIC_DEPS cecbs_highlevel
  PRIVATE_DEPS CLI11::CLI11 $<$<BOOL:${CAIRO_FOUND}>:PkgConfig::CAIRO>)
if(CAIRO_FOUND)
  target_compile_definitions(cecbs_tools PRIVATE CECBS_HAVE_CAIRO)
endif()
# `cecbs --version` (tools::version()) reports the project's version, from one place.
target_compile_definitions(cecbs_tools PRIVATE CECBS_VERSION_STRING="${PROJECT_VERSION}")

add_executable(cecbs cli/main.cpp)
target_link_libraries(cecbs PRIVATE cecbs_tools CLI11::CLI11)
cecbs_warnings(cecbs)

if(pybind11_FOUND)
  add_subdirectory(python)
endif()
