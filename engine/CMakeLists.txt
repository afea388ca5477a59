# engine: the Bullet world, the checks, the reports and the event loop.
# Depends on controller and models; Bullet is linked PRIVATE.
add_library(cobuild_engine
  bullet_scene.cc
  convex_decomposition.cc
  drive_checker.cc
  referee.cc
  report.cc
  simulation.cc
  stability.cc
  validation.cc)
add_library(cobuild::engine ALIAS cobuild_engine)
target_link_libraries(cobuild_engine
  PUBLIC cobuild::controller cobuild::models
  PRIVATE cobuild::bullet)

# The command-line tool: the only targets that see every module. Replays
# (run log -> render snapshots) are a library of their own for the tests.
add_library(cobuild_replay cli/replay.cc)
add_library(cobuild::replay ALIAS cobuild_replay)
target_link_libraries(cobuild_replay PUBLIC cobuild::engine cobuild::render cobuild::models)
add_executable(cobuild
  cli/commands.cc
  cli/main.cc)
target_link_libraries(cobuild PRIVATE cobuild::replay cobuild::engine cobuild::controller cobuild::models
  cobuild::render cobuild::worlds)
target_compile_definitions(cobuild PRIVATE COBUILD_VERSION="${PROJECT_VERSION}")
