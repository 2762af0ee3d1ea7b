find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per folder: tests/<module>/*.cpp -> test_<module>.
function(dustagg_test module)
  cmake_parse_arguments(T "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    message(WARNING "tests/${module} has no test sources yet")
    return()
  endif()
  add_executable(test_${module} ${sources})
  target_link_libraries(test_${module} PRIVATE ${T_DEPS} GTest::gtest_main)
  target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${module} PRIVATE DUSTAGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    DUSTAGG_BINARY="$<TARGET_FILE:dustagg>")
  gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60)
endfunction()

dustagg_test(core DEPS dustagg_core)
dustagg_test(physics DEPS dustagg_physics dustagg_state)
dustagg_test(rigid DEPS dustagg_rigid)
dustagg_test(engine DEPS dustagg_experiments dustagg_growth dustagg_integrator dustagg_io)
dustagg_test(io DEPS dustagg_io nlohmann_json::nlohmann_json)
add_dependencies(test_io dustagg)
dustagg_test(metrics DEPS dustagg_metrics dustagg_io)
add_dependencies(test_metrics dustagg)
dustagg_test(growth DEPS dustagg_io dustagg_growth dustagg_experiments nlohmann_json::nlohmann_json)
add_dependencies(test_growth dustagg)
# the stop signals' own test (tests/growth/test_stop_signals.cpp): the one piece of the command line tested in-process
target_sources(test_growth PRIVATE ${PROJECT_SOURCE_DIR}/src/cli/stop_signal.cpp)
dustagg_test(weld DEPS dustagg_io dustagg_growth dustagg_experiments nlohmann_json::nlohmann_json)
add_dependencies(test_weld dustagg)

# The Python scripts of the studies and benchmarks (scripts/): one ctest per tests/scripts/test_*.py, run by the
# Debian python3 that setup.sh gives numpy to (the python3 first on PATH may be another build without it).
set(DUSTAGG_PYTHON /usr/bin/python3 CACHE FILEPATH "python3 with numpy, for the script tests")
file(GLOB script_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_*.py)
foreach(test_file ${script_tests})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME scripts.${name} COMMAND ${DUSTAGG_PYTHON} -m unittest -v ${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
  set_tests_properties(scripts.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "DUSTAGG_BINARY=$<TARGET_FILE:dustagg>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
