cmake_minimum_required(VERSION 3.25)
project(cobuild VERSION 0.1.0 LANGUAGES C CXX)

# cobuild: a physics-backed simulator for decentralized robot construction.
# One library target per folder; the link lines below are the architecture:
#   models     <- nothing of ours
#   controller <- models (+ Eigen)
#   engine     <- controller, models (+ Bullet)
#   render     <- models (+ OSMesa, libpng)
#   cobuild    <- all of them (the CLI, cli/)

option(COBUILD_WERROR "Treat warnings as errors (on in CI)" OFF)
option(COBUILD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COBUILD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(COBUILD_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(COBUILD_FUZZ "Link the loaders' fuzz harnesses with libFuzzer (clang; scripts/fuzz.sh)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(CobuildOptions)
include(CobuildDependencies)

add_subdirectory(models)
add_subdirectory(controller)
add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(worlds)
add_subdirectory(cli)

if(COBUILD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COBUILD_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(CobuildPackage)
