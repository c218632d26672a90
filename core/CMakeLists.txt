# cecbs_core: geometry, bodies, agents, scenarios, trajectories, status, termination,
# logging and the YAML formats. Public headers depend on Eigen and the standard
# library only; yaml-cpp and libyaml are private dependencies of the readers and writers.
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
cecbs_module(core
  SOURCES ${core_sources}
  PUBLIC_DEPS Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS yaml-cpp PkgConfig::LIBYAML)
