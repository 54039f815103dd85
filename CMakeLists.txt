cmake_minimum_required(VERSION 3.22)
project(shelfplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHELFPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHELFPLAN_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SHELFPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHELFPLAN_BUILD_BENCH "Build Google Benchmark targets" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ShelfplanWarnings)
if(SHELFPLAN_FUZZ)
  # Fuzz builds compile only the file readers (tests/fuzz/CMakeLists.txt).
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(yaml-cpp REQUIRED)
  add_subdirectory(tests/fuzz ${CMAKE_BINARY_DIR}/fuzz-build)
  return()
endif()
include(ShelfplanDependencies)
include(ShelfplanLibrary)

# One library per folder; dependencies point one way: geometry <- optim <- sim <- engine.
add_subdirectory(geometry)
add_subdirectory(optim)
add_subdirectory(sim)
add_subdirectory(engine)

if(SHELFPLAN_BUILD_TESTS)
  enable_testing()
  include(ShelfplanTest)
  add_subdirectory(tests)
endif()
