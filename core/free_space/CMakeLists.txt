# cecbs_free_space: the free space of a disk among obstacles, other agents ignored:
# the exact shortest path (the lower bound's yardstick and the low level's guide),
# the one-sided reachability tests, and the random scenario generator that needs them; and
# the shortest curves of a car (Dubins, Reeds-Shepp) from OMPL.
file(GLOB free_space_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
cecbs_module(free_space
  SOURCES ${free_space_sources}
  PUBLIC_DEPS cecbs_core
  PRIVATE_DEPS cecbs::ompl)
