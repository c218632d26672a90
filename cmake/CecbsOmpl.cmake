# cecbs_ompl_target(): the imported target cecbs::ompl over the variables that
# OMPL's package config sets. Only OMPL's own include folder (OMPL_INCLUDE_DIR):
# OMPL_INCLUDE_DIRS also lists /usr/include, which as -isystem would break
# libstdc++'s #include_next. An imported target's includes are system includes,
# so OMPL's (and Boost's) warnings stay out of ours.
function(cecbs_ompl_target)
  if(TARGET cecbs::ompl)
    return()
  endif()
  # libompl itself, the first of OMPL_LIBRARIES: the rest (Boost's
  # serialization, filesystem and system, ODE) are libompl's own dependencies,
  # which the shared library names itself, and whose .so links Debian ships
  # only with their -dev packages.
  list(GET OMPL_LIBRARIES 0 ompl_library)
  add_library(cecbs::ompl INTERFACE IMPORTED GLOBAL)
  set_target_properties(cecbs::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${ompl_library}")
endfunction()
