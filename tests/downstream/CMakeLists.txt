# A project that uses an installed cobuild, as a team would in its own
# repository (docs/CI.md): stability tests of its blueprints, and a program
# that links the libraries. Configured, built and tested by
# tests/downstream/check.sh against a copy installed in a temporary prefix.
cmake_minimum_required(VERSION 3.25)
project(cobuild_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(cobuild 0.1 REQUIRED)
enable_testing()

# the bridge as committed: it must stand, build, and build as the baseline says
cobuild_add_stability_test(bridge WORLD bridge.yaml BASELINE bridge.baseline.yaml ROBOTS 2 1)
# a shipped world, from the installed package
cobuild_add_stability_test(tower WORLD ${COBUILD_WORLDS_DIR}/examples/tower3.yaml SEEDS 1 2)

# the libraries as imported targets
add_executable(count_parts count_parts.cc)
target_link_libraries(count_parts PRIVATE cobuild::models)
add_test(NAME count_parts COMMAND count_parts ${COBUILD_WORLDS_DIR}/examples/tower3.yaml)
set_tests_properties(count_parts PROPERTIES PASS_REGULAR_EXPRESSION "tower-3: 3 parts")
