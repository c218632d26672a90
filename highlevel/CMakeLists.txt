# cecbs_highlevel: the CE-CBS constraint tree.
file(GLOB highlevel_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
cecbs_module(highlevel
  SOURCES ${highlevel_sources}
  PUBLIC_DEPS cecbs_lowlevel cecbs_formats
  PRIVATE_DEPS yaml-cpp)
