# Benchmarks: test/bench/bench_<module>_<name>.cpp -> build/bin/bench_<module>_<name>,
# linked against cecbs_<module>. Not registered as tests: timings live here, not in tests.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX MATCH "^bench_([a-z]+)_" _ ${stem})
  set(module ${CMAKE_MATCH_1})
  if(TARGET cecbs_${module})
    add_executable(${stem} ${src})
    # Benchmarks read their scenes with the readers of cecbs_formats, and may steer cars with the
    # curves of cecbs_free_space.
    target_link_libraries(${stem} PRIVATE cecbs_${module} cecbs_formats cecbs_free_space)
    # Like the white-box tests, a benchmark may include its module's private headers.
    target_include_directories(${stem} PRIVATE ${PROJECT_SOURCE_DIR}/${module}/src)
    target_compile_definitions(${stem} PRIVATE CECBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               CECBS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
    cecbs_warnings(${stem})
  endif()
endforeach()
