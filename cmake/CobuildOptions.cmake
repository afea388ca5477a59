# Compiler flags shared by every cobuild target, through the INTERFACE target
# cobuild_flags. Determinism across builds: no fast-math, no -march=native,
# no fused multiply-add contraction.

# The flags are for cobuild's own build only (BUILD_INTERFACE): a project
# that links the installed libraries gets the include folder, not our
# warnings.
add_library(cobuild_flags INTERFACE)
target_compile_options(cobuild_flags INTERFACE $<BUILD_INTERFACE:
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -ffp-contract=off -fno-fast-math>)
# GCC 12 warns falsely about std::string concatenation (-Wrestrict, GCC bug
# 105651, fixed in GCC 13); it would break -Werror builds on Debian 12.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(cobuild_flags INTERFACE $<BUILD_INTERFACE:-Wno-restrict>)
endif()
if(COBUILD_WERROR)
  target_compile_options(cobuild_flags INTERFACE $<BUILD_INTERFACE:-Werror>)
endif()
if(COBUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COBUILD_FUZZ needs clang (CXX=clang++-14): libFuzzer is clang's")
  endif()
  target_compile_options(cobuild_flags INTERFACE $<BUILD_INTERFACE:
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer>)
  target_link_options(cobuild_flags INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)
endif()
if(COBUILD_SANITIZE)
  target_compile_options(cobuild_flags INTERFACE $<BUILD_INTERFACE:
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined>)
  target_link_options(cobuild_flags INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)
endif()

# Every project header is included by its folder: #include "models/blueprint.h"
# (installed under include/cobuild/).
target_include_directories(cobuild_flags INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/cobuild>)
