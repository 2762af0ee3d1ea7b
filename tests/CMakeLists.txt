find_package(GTest REQUIRED)
include(GoogleTest)

function(dustagg_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE DUSTAGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

dustagg_test(test_core SOURCES core/test_rng.cpp DEPS dustagg_core)
dustagg_test(test_physics SOURCES physics/test_van_der_waals.cpp physics/test_paper_contact.cpp physics/test_stiffness.cpp DEPS dustagg_physics dustagg_state)
