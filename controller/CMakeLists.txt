# controller: the robots' decisions: the controller interface and registry,
# the paper's algorithms (ordering, partitioning, its team) and the
# centralized baseline.
# Depends on models and Eigen only: no Bullet, no OpenGL.
add_library(cobuild_controller
  access_graph.cc
  centralized/scheduler.cc
  demanding_mass.cc
  floor_planner.cc
  ground_team.cc
  hull_vertex_swap.cc
  log_mass.cc
  mass_function.cc
  partition_experiment.cc
  paper/agents.cc
  paper/team.cc
  partition_geometry.cc
  registry.cc
  traffic.cc)
add_library(cobuild::controller ALIAS cobuild_controller)
target_link_libraries(cobuild_controller PUBLIC cobuild::models Eigen3::Eigen)
