# render: off-screen frames with OSMesa and PNG/movie output.
# Depends on models only; OSMesa, OpenGL and libpng are linked PRIVATE.
add_library(cobuild_render
  frame_writer.cc
  osmesa_context.cc
  png_writer.cc
  renderer.cc)
add_library(cobuild::render ALIAS cobuild_render)
target_link_libraries(cobuild_render
  PUBLIC cobuild::models
  PRIVATE PkgConfig::OSMESA PNG::PNG)
