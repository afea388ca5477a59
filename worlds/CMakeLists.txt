# worlds: the shipped worlds and the C++ generators that write them; the
# generators are also the scene builders of the tests and benchmarks.
add_library(cobuild_worlds generators/airplane.cc generators/scenes.cc generators/shipped.cc
            generators/world_text.cc)
add_library(cobuild::worlds ALIAS cobuild_worlds)
target_link_libraries(cobuild_worlds PUBLIC cobuild::models PRIVATE cobuild::controller)
