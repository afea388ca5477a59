# engine: the Bullet world, the checks, the reports and the event loop.
# Depends on controller and models; Bullet and GLPK are linked PRIVATE.
add_library(cobuild_engine
  baseline.cc
  bullet_scene.cc
  convex_decomposition.cc
  derivation.cc
  drive_checker.cc
  equilibrium.cc
  junit.cc
  referee.cc
  report.cc
  simulation.cc
  stability.cc
  validation.cc)
add_library(cobuild::engine ALIAS cobuild_engine)
target_link_libraries(cobuild_engine
  PUBLIC cobuild::controller cobuild::models
  PRIVATE cobuild::bullet cobuild::glpk)
