# cecbs_module(NAME SOURCES... DEPS ...): one library target per source folder.
# Public headers live in <folder>/include/cecbs/<folder>/ so that an install puts
# them under include/cecbs/. Each library is installed and exported as
# cecbs::<name>, the same name as its in-tree alias (CecbsPackage.cmake writes the
# package config that imports them).
# -Wno-restrict: GCC 12 reports false -Wrestrict positives inside libstdc++'s
# std::string when it inlines assignments at -O2 (GCC bug 105329); they point
# into char_traits.h, never at our code.
function(cecbs_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
endfunction()

function(cecbs_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(cecbs_${name} ${M_SOURCES})
  add_library(cecbs::${name} ALIAS cecbs_${name})
  target_include_directories(cecbs_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(cecbs_${name} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  # Public headers need C++20 (std::span, defaulted operator==); consumers get it too.
  target_compile_features(cecbs_${name} PUBLIC cxx_std_20)
  set_target_properties(cecbs_${name} PROPERTIES EXPORT_NAME ${name})
  # The Python module (tools/python) links the module libraries into a shared object.
  if(pybind11_FOUND)
    set_target_properties(cecbs_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  cecbs_warnings(cecbs_${name})
  # The readers (core, formats) and the planner block (highlevel) get libFuzzer's coverage
  # instrumentation; the other modules are not fuzzed and stay as fast as before.
  if(CECBS_FUZZ AND name MATCHES "^(core|formats|highlevel)$")
    target_compile_options(cecbs_${name} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
  install(TARGETS cecbs_${name} EXPORT cecbsTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.hpp")
  set_property(GLOBAL APPEND PROPERTY CECBS_MODULES cecbs_${name})
endfunction()
