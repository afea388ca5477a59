# The command-line tool: the only targets that see every module. Replays
# (run log -> render snapshots) are a library of their own for the tests.
add_library(cobuild_replay replay.cc)
add_library(cobuild::replay ALIAS cobuild_replay)
target_link_libraries(cobuild_replay PUBLIC cobuild::engine cobuild::render cobuild::models)
add_executable(cobuild
  commands.cc
  main.cc
  sweep.cc)
target_link_libraries(cobuild PRIVATE cobuild::replay cobuild::engine cobuild::controller cobuild::models
  cobuild::render cobuild::worlds)
target_compile_definitions(cobuild PRIVATE COBUILD_VERSION="${PROJECT_VERSION}"
  COBUILD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
