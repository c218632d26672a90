# libFuzzer targets for the readers (CECBS_FUZZ, clang): fuzz_<name> feeds its input to
# the reading function the CLI uses, from memory. Seeds: the bundled scenarios and test
# fixtures, sorted into scenarios and solutions here at configure time, beside the small
# curated seeds/<name>/ (MovingAI files, planner blocks); regressions/<name>/ holds inputs
# that once were findings. run.sh fuzzes each target for a bounded time (CI).
set(CECBS_FUZZ_TARGETS scenario solution movingai planner instances)

set(seed_root ${CMAKE_CURRENT_BINARY_DIR}/seeds)
file(REMOVE_RECURSE ${seed_root})
file(MAKE_DIRECTORY ${seed_root}/scenario ${seed_root}/solution)
file(GLOB_RECURSE yaml_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/*.yaml
     ${PROJECT_SOURCE_DIR}/test/data/*.yaml)
foreach(f ${yaml_files})
  file(READ ${f} text)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
  string(REPLACE "/" "_" seed_name ${rel})
  if(text MATCHES "(^|\n)(schedule|status):")
    file(COPY_FILE ${f} ${seed_root}/solution/${seed_name})
  elseif(text MATCHES "(^|\n)agents:")
    file(COPY_FILE ${f} ${seed_root}/scenario/${seed_name})
  endif()
endforeach()

foreach(name ${CECBS_FUZZ_TARGETS})
  set(target fuzz_${name})
  add_executable(${target} ${target}.cpp)
  if(name STREQUAL planner)
    target_link_libraries(${target} PRIVATE cecbs_highlevel)
  else()
    target_link_libraries(${target} PRIVATE cecbs_formats)
  endif()
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  cecbs_warnings(${target})
  set(dirs)
  foreach(dir ${seed_root}/${name} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}
          ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    if(EXISTS ${dir})
      list(APPEND dirs ${dir})
    endif()
  endforeach()
  # One pass over the seeds and regressions, no fuzzing (-runs=0): a fast regression test.
  add_test(NAME fuzz/${name} COMMAND ${target} -runs=0 -rss_limit_mb=1024 -timeout=10
                                       -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- ${dirs})
  set_tests_properties(fuzz/${name} PROPERTIES TIMEOUT ${CECBS_TEST_TIMEOUT})
endforeach()
