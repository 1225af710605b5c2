cmake_minimum_required(VERSION 3.25)
project(lost VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "LOST: Localization-Space Trails for robot teams, on Fast DDS")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Before anything that can fail: a first configure that stops at a missing
# package would otherwise cache /usr/local, and no later run could tell it
# from a prefix the user chose.
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX /usr CACHE PATH "Install prefix: a system runtime goes in /usr" FORCE)
endif()

option(LOST_BUILD_TESTS "Build the GoogleTest suites" ON)
option(LOST_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(LOST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LOST_FUZZ "Build the libFuzzer targets of test/fuzz (clang; the fuzz preset)" OFF)

include(cmake/Warnings.cmake)      # the one place for warnings: target lost::warnings
include(cmake/Sanitizers.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(core)
add_subdirectory(report)
add_subdirectory(drivers)
add_subdirectory(sim)
add_subdirectory(dds)
add_subdirectory(robot_agent)
add_subdirectory(rosbot)
add_subdirectory(monitor)

include(cmake/Install.cmake)

if(LOST_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(test)
endif()
if(LOST_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(LOST_FUZZ)
  add_subdirectory(test/fuzz)
endif()
