# cecbs_core: geometry, bodies, agents, scenarios and their checks, trajectories,
# solutions, status, termination, logging and number text. Depends on Eigen and the
# standard library only. Two libraries sit beside it in this folder, each with its
# own include folder: cecbs_free_space (free_space/: shortest paths, reachability,
# the lower bound, the generator) and cecbs_formats (formats/: every reader, writer
# and importer), with dependencies flowing core <- free_space <- formats.
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
cecbs_module(core
  SOURCES ${core_sources}
  PUBLIC_DEPS Eigen3::Eigen Threads::Threads)

add_subdirectory(free_space)
add_subdirectory(formats)
