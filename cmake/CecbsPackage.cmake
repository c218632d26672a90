# The installable package: `cmake --install build --prefix P` puts the headers in
# P/include/cecbs/, the module libraries and the `cecbs` program in P/lib and
# P/bin, and a package config in P/lib/cmake/cecbs/, so that another project can
#   find_package(cecbs REQUIRED)
#   target_link_libraries(app PRIVATE cecbs::cecbs)
# cecbs::cecbs links every module library (cecbs::core ... cecbs::tools).
include(CMakePackageConfigHelpers)

# In the tree the name `cecbs` belongs to the program, so the umbrella target is
# cecbs_all here and exported (and aliased) as cecbs::cecbs.
get_property(cecbs_modules GLOBAL PROPERTY CECBS_MODULES)
add_library(cecbs_all INTERFACE)
add_library(cecbs::cecbs ALIAS cecbs_all)
target_link_libraries(cecbs_all INTERFACE ${cecbs_modules})
set_target_properties(cecbs_all PROPERTIES EXPORT_NAME cecbs)
install(TARGETS cecbs_all EXPORT cecbsTargets)
install(TARGETS cecbs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(cecbs_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cecbs)
install(EXPORT cecbsTargets NAMESPACE cecbs:: DESTINATION ${cecbs_config_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/cecbsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/cecbsConfig.cmake INSTALL_DESTINATION ${cecbs_config_dir})
# 0.x: a minor release may change the API, so only the same minor version matches.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cecbsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cecbsConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/cecbsConfigVersion.cmake ${CMAKE_CURRENT_LIST_DIR}/CecbsOmpl.cmake
  DESTINATION ${cecbs_config_dir})
