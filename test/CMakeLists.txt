# One Catch2 executable per test file (test/<folder>/test_<file>.cpp mirrors
# <folder>/src/<file>.cpp), so one file's failure to build never hides the rest.
# Tests may read the shipped data (CECBS_SOURCE_DIR) and ../shared (CECBS_SHARED_DIR).

# Per-test limits [s], sized for the sanitizer build (about 10x slower than
# Release) with ctest -j on a loaded machine: every test not tagged [slow] takes
# under 5 s in Release, the slowest [slow] one about 30-60 s.
set(CECBS_TEST_TIMEOUT 180)
set(CECBS_SLOW_TEST_TIMEOUT 900)

# cecbs_tests(MODULE [FOLDER f] [DEPS ...]): the tests of cecbs_<MODULE>, whose sources
# are in <f>/src (f is MODULE unless given); DEPS are what some of its tests also read.
function(cecbs_tests module)
  cmake_parse_arguments(T "" "FOLDER" "DEPS" ${ARGN})
  if(NOT T_FOLDER)
    set(T_FOLDER ${module})
  endif()
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${T_FOLDER}/test_*.cpp)
  foreach(src ${test_sources})
    get_filename_component(stem ${src} NAME_WE)
    set(name ${module}_${stem})
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE cecbs_${module} ${T_DEPS} Catch2::Catch2WithMain)
    # White-box tests may include their module's private headers (e.g. collision's
    # FCL settings, which are not installed: only collision/ sees FCL).
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/${T_FOLDER}/src)
    target_compile_definitions(${name} PRIVATE
      CECBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      CECBS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
      CECBS_BINARY_DIR="${PROJECT_BINARY_DIR}")
    cecbs_warnings(${name})
    # Tests tagged [slow] (whole bundled scenarios over many seeds, dense-sampling
    # sweeps) get the label "slow" (ctest -LE slow skips them) and the longer limit.
    file(READ ${src} test_text)
    string(FIND "${test_text}" "[slow]" slow_at)
    if(slow_at EQUAL -1)
      catch_discover_tests(${name} TEST_PREFIX "${module}/" PROPERTIES TIMEOUT ${CECBS_TEST_TIMEOUT})
    else()
      catch_discover_tests(${name} TEST_PREFIX "${module}/" TEST_SPEC "~[slow]"
                           PROPERTIES TIMEOUT ${CECBS_TEST_TIMEOUT})
      catch_discover_tests(${name} TEST_PREFIX "${module}/" TEST_SPEC "[slow]"
                           PROPERTIES TIMEOUT ${CECBS_SLOW_TEST_TIMEOUT} LABELS slow)
    endif()
  endforeach()
endfunction()

cecbs_tests(core)
cecbs_tests(free_space FOLDER core/free_space DEPS cecbs_formats)
cecbs_tests(formats FOLDER core/formats)
cecbs_tests(collision DEPS cecbs_formats cecbs_free_space)
cecbs_tests(smoothing)
cecbs_tests(lowlevel)
cecbs_tests(highlevel)
cecbs_tests(tools DEPS tinyxml2::tinyxml2)

add_subdirectory(bench)
if(CECBS_FUZZ)
  add_subdirectory(fuzz)
endif()

# The Python module's tests (tools/python/tests), run by pytest with the
# module of this build and its `cecbs` program (they compare plans with it).
if(TARGET _cecbs)
  get_property(python_path GLOBAL PROPERTY CECBS_PYTHON_PATH)
  add_test(NAME python/pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tools/python/tests)
  set_tests_properties(python/pytest PROPERTIES TIMEOUT ${CECBS_TEST_TIMEOUT}
    ENVIRONMENT "PYTHONPATH=${python_path};CECBS_BIN=$<TARGET_FILE:cecbs>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endif()
