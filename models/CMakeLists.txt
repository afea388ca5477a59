# models: parts, blueprints, the two graphs, worlds, and their loaders.
# Depends on nothing of ours. yaml-cpp and assimp stay inside the loaders.
add_library(cobuild_models
  blueprint.cc
  atomic_file.cc
  blueprint_writer.cc
  error.cc
  geometry.cc
  json_writer.cc
  mesh_loader.cc
  world.cc
  yaml_loader.cc
  yaml_tree.cc)
add_library(cobuild::models ALIAS cobuild_models)
target_link_libraries(cobuild_models
  PUBLIC cobuild_flags Eigen3::Eigen
  PRIVATE yaml-cpp assimp::assimp)
