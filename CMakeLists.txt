cmake_minimum_required(VERSION 3.22)
project(sdafarm VERSION 0.1.0 DESCRIPTION "Damage-aware removal-order planning on a simulation farm" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Physics is the hot path: optimise by default, keep symbols for the profiler.
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SdaOptions)   # sda_options: warnings, -Werror, sanitizers (linked PRIVATE)
include(CTest)

# Every library is linked into the Python module as well as the programs.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL 5.5 REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(MuJoCo 2.2 REQUIRED)      # cmake/FindMuJoCo.cmake: Debian's config is broken
find_package(cppzmq REQUIRED)
find_package(LCM REQUIRED)        # cmake/FindLCM.cmake: Debian ships no config file
find_package(sdformat12 REQUIRED)  # sda scene import: SDFormat worlds
find_package(urdfdom REQUIRED)     # sda scene import: URDF
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)  # the farm key
find_package(nlohmann_json 3 REQUIRED)

# Version, git revision, engine versions and compiler for every report, refreshed at each build.
set(SDA_BUILD_INFO ${PROJECT_BINARY_DIR}/generated/build_info.h)
add_custom_target(sda_build_info ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${SDA_BUILD_INFO}
          -DPROJECT_VERSION=${PROJECT_VERSION} -DSimbody_VERSION=${Simbody_VERSION} -DMuJoCo_VERSION=${MuJoCo_VERSION}
          -DCMAKE_CXX_COMPILER_ID=${CMAKE_CXX_COMPILER_ID} -DCMAKE_CXX_COMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION}
          -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${SDA_BUILD_INFO}
  COMMENT "build info")

add_subdirectory(lcmtypes)
add_subdirectory(common)
add_subdirectory(worker)
add_subdirectory(coordinator)
add_subdirectory(apps)

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

option(SDA_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
if(SDA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
