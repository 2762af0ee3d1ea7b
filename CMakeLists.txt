cmake_minimum_required(VERSION 3.25)
project(dustagg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DUSTAGG_NATIVE "Optimise for this machine's CPU (-march=native)" ON)
option(DUSTAGG_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DUSTAGG_BUILD_BENCH "Build the Google Benchmark programs" ON)

# No FMA contraction: results are then the same bit for bit whatever -march is,
# which keeps runs reproducible across the machines of a cluster.
# -fno-math-errno and -fno-trapping-math let the force loop vectorise; neither
# changes any IEEE result.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno -fno-trapping-math)
if(DUSTAGG_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)

configure_file(src/core/version.hpp.in ${CMAKE_BINARY_DIR}/generated/core/version.hpp @ONLY)

# One library per module, made of every .cpp in src/<module>/; dependencies
# point one way: core <- state <- physics / neighbour <- interaction <-
# diagnostics <- integrator <- experiments, metrics, growth <- io <- cli.
function(dustagg_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(sources)
    add_library(dustagg_${name} STATIC ${sources})
    target_include_directories(dustagg_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(dustagg_${name} PUBLIC ${M_DEPS})
  else()
    add_library(dustagg_${name} INTERFACE)
    target_include_directories(dustagg_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(dustagg_${name} INTERFACE ${M_DEPS})
  endif()
endfunction()

add_subdirectory(src)

if(DUSTAGG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DUSTAGG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(tools)
