# cecbs_lowlevel: space-time constrained RRT* with the minimum-angle rule.
file(GLOB lowlevel_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
cecbs_module(lowlevel
  SOURCES ${lowlevel_sources}
  PUBLIC_DEPS cecbs_collision cecbs_smoothing cecbs_free_space
  PRIVATE_DEPS nanoflann::nanoflann)
