# cecbs_formats: the file formats, every reader and writer in one library: the
# scenario and solution YAML, atomic writes, and the importers (MovingAI,
# libMultiRobotPlanning, Continuous-CBS). Public headers depend on core only;
# yaml-cpp, libyaml and tinyxml2 are private. The MovingAI importer's random
# agents take their reachability from cecbs_free_space (free-cell components).
file(GLOB formats_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
cecbs_module(formats
  SOURCES ${formats_sources}
  PUBLIC_DEPS cecbs_core
  PRIVATE_DEPS cecbs_free_space yaml-cpp PkgConfig::LIBYAML tinyxml2::tinyxml2)
