find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(cobuild_tests
  models/atomic_file_test.cc
  models/blueprint_test.cc
  models/blueprint_writer_test.cc
  models/geometry_test.cc
  models/json_writer_test.cc
  models/yaml_loader_test.cc
  controller/controller_test.cc
  controller/demanding_mass_test.cc
  controller/floor_planner_test.cc
  controller/hull_vertex_swap_test.cc
  controller/mass_function_test.cc
  controller/partition_geometry_test.cc
  controller/traffic_test.cc
  controller/paper/agents_test.cc
  controller/paper/team_test.cc
  engine/convex_decomposition_test.cc
  engine/derivation_test.cc
  engine/drive_checker_test.cc
  engine/equilibrium_test.cc
  engine/faults_test.cc
  engine/golden_runs_test.cc
  engine/simulation_test.cc
  engine/referee_test.cc
  engine/shipped_worlds_test.cc
  engine/stability_property_test.cc
  engine/stability_test.cc
  engine/validation_test.cc
  render/renderer_test.cc
  render/replay_test.cc)
target_link_libraries(cobuild_tests PRIVATE cobuild::replay cobuild::engine cobuild::controller cobuild::models cobuild::render
  cobuild::worlds GTest::gtest GTest::gtest_main)
target_include_directories(cobuild_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cobuild_tests PRIVATE
  COBUILD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  COBUILD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(cobuild_tests DISCOVERY_TIMEOUT 60)

# The command-line tool, end to end: exit codes and messages (SPEC §8).
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
set(cli $<TARGET_FILE:cobuild>)
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/data/bad)
set(examples ${PROJECT_SOURCE_DIR}/worlds/examples)
function(cli_test name code regex)
  add_test(NAME cli.${name} COMMAND ${expect} ${code} ${regex} ${cli} ${ARGN})
endfunction()
cli_test(help 0 "commands:" --help)
cli_test(version 0 "^cobuild [0-9]+\\.[0-9]+" --version)
cli_test(validate_help 0 "usage: cobuild validate" validate --help)
cli_test(inspect_help 0 "usage: cobuild inspect" inspect --help)
cli_test(unknown_command 2 "unknown command 'bogus'" bogus)
cli_test(unknown_option 2 "unknown option '--frobnicate'" validate ${examples}/tower3.yaml --frobnicate)
cli_test(run_tower 0 "tower-3: complete 3/3 parts .* 0 violations" run ${examples}/tower3.yaml)
cli_test(run_bad_option 2 "--assembly must be an integer" run ${examples}/tower3.yaml --assembly zero)
cli_test(validate_tower 0 "^ok$" validate ${examples}/tower3.yaml)
cli_test(validate_hallway_world 0 "^ok$" validate ${examples}/hallway_world.yaml)
# the leaning tower (issue #18): the 7th block tips it, far below the block
cli_test(validate_leaning_tower 1 "missing dependency: b06: not stable with its Gp ancestors placed: .*first to give way: b01 \\(it rested on b00\\).*no single nearby part makes it stable"
  validate ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/leaning_tower.yaml)
cli_test(run_leaning_tower 1 "violation: unstable b06 at t = "
  run ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/leaning_tower.yaml)
cli_test(run_leaning_tower_clips 1 "failure movies: 2 clips in"
  run ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/leaning_tower.yaml --failure-movies ${CMAKE_CURRENT_BINARY_DIR}/leaning_tower_clips)
cli_test(validate_failure_movies_need_physics 2 "--failure-movies needs the physics checks"
  validate ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/leaning_tower.yaml --no-physics --failure-movies ${CMAKE_CURRENT_BINARY_DIR}/unused)
# faults (README "Faults"): from the world file, from the command line, and bad ones
cli_test(run_faults_from_the_world 1 "^  faults: a0 lost at 5.0 s, d1 lost at 20.0 s, [0-9]+ messages lost, [0-9]+ delayed, [0-9]+ claims released. without faults complete in"
  run ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/faulty_hallway.yaml)
cli_test(run_lose_robot 0 "^  faults: a1 lost at 40.0 s, 0 messages lost"
  run ${examples}/hallway_world.yaml --lose-robot a1@40 --no-fault-cost)
# lost where a part goes: honestly stuck, saying so
cli_test(run_lost_where_a_part_goes 1 "stuck: a0 at .* wants to place h0: placing h0 would put it where a lost robot stands"
  run ${examples}/hallway_world.yaml --lose-robot a1@12.5 --no-fault-cost)
cli_test(run_lose_robot_syntax 2 "--lose-robot takes ID@T \\(as a1@120, several comma-separated\\), got 'a1'"
  run ${examples}/tower3.yaml --lose-robot a1)
cli_test(run_lose_absent_robot 2 "cobuild: error: --lose-robot: cannot lose a5: the run has 3 assembly robots \\(a0..a2\\)"
  run ${examples}/tower3.yaml --lose-robot a5@1)
cli_test(run_certain_message_loss 2 "--message-loss is a probability below 1, got '1'" run ${examples}/tower3.yaml --message-loss 1)
cli_test(run_faults_absent_robot 2 "faults_absent_robot.yaml:5:24: error: cannot lose d2: the run has 2 delivery robots \\(d0..d1\\)"
  run ${bad}/faults_absent_robot.yaml)
# JUnit XML of validate, run and sweep against the schema CI tools read (xmllint)
add_test(NAME cli.junit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/junit.sh ${cli}
  ${CMAKE_CURRENT_SOURCE_DIR}/data/junit.xsd ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/junit)
# sweeps: rows, -j 1 = -j 2, --index, resume after a killed worker or sweep,
# GNU parallel and Slurm array tasks (scripts/slurm_sweep.sh); plots
add_test(NAME cli.sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep.sh ${cli} ${PROJECT_SOURCE_DIR}/worlds
  ${PROJECT_SOURCE_DIR}/scripts ${CMAKE_CURRENT_BINARY_DIR}/sweep)
add_test(NAME cli.plot COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot.sh ${cli} ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep
  ${CMAKE_CURRENT_BINARY_DIR}/plot)
# docs/REPRODUCTION.md's statistics (scripts/reproduce_report.py; scipy of the system's python)
add_test(NAME scripts.reproduce_report COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/reproduce_report_test.py
  ${PROJECT_SOURCE_DIR}/scripts ${CMAKE_CURRENT_BINARY_DIR}/reproduce_report)
# baselines of run and validate: strict and completion-only, tolerances, bad files
add_test(NAME cli.baseline COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/baseline.sh ${cli} ${PROJECT_SOURCE_DIR}/worlds
  ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/baseline)
# a concave mesh, simulated as its convex pieces (engine/convex_decomposition.h)
cli_test(validate_cradle 0 "^ok$" validate ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/cradle.yaml)
cli_test(validate_missing_file 2 "nothere.yaml: error: no such file" validate ${bad}/nothere.yaml)
cli_test(validate_overlapping_parts 2 "overlap.yaml:12:5: error: part 'b1' overlaps part 'b0' \\(line 11\\) by 0.1 m at their targets" validate ${bad}/overlap.yaml)
cli_test(validate_unknown_key 2 "unknown_key.yaml:6:5: error: unknown key 'colour'" validate ${bad}/unknown_key.yaml)
# hostile inputs: memory within limits (under a 2 GiB cap), meshes that lie, YAML
add_test(NAME cli.hostile_sizes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile.sh ${cli} ${bad})
cli_test(validate_mesh_flat 2 "mesh_flat.yaml:4:17: error: mesh 'flat.obj' of type 'thing' is flat \\(0.2 x 0.2 x 0 m\\)" validate ${bad}/mesh_flat.yaml)
cli_test(validate_mesh_flat_drawn 0 "^ok$" validate ${bad}/mesh_flat.yaml --no-physics)
cli_test(validate_below_ground 2 "below_ground.yaml:7:5: error: part 'sunk' reaches 0.05 m below the ground \\(z = 0\\) at its target: a part cannot stand inside the ground" validate ${bad}/below_ground.yaml --no-physics)
cli_test(validate_mesh_overlap 2 "mesh_overlap.yaml:7:5: error: part 'b' overlaps part 'a' \\(line 6\\) by 0.05[0-9]* m at their targets, as the physics checks simulate them \\(a mesh as its convex pieces\\)" validate ${bad}/mesh_overlap.yaml)
cli_test(run_mesh_overlap 2 "mesh_overlap.yaml:7:5: error: part 'b' overlaps part 'a'" run ${bad}/mesh_overlap.yaml)
cli_test(validate_mesh_overlap_drawn 0 "^ok$" validate ${bad}/mesh_overlap.yaml --no-physics)
cli_test(validate_cylinder_overlap 2 "cylinder_overlap.yaml:10:5: error: part 'block' overlaps part 'drum' \\(line 9\\) by 0.02[0-9]* m at their targets, as the physics checks simulate them: two parts" validate ${bad}/cylinder_overlap.yaml)
cli_test(validate_mesh_in_wall 2 "mesh_in_wall.yaml:7:7: error: part 'a' overlaps wall 1 by 0.02[0-9]* m at its target, as the physics checks simulate them \\(a mesh as its convex pieces\\): a part cannot stand inside a wall" validate ${bad}/mesh_in_wall.yaml)
cli_test(validate_mesh_open 2 "mesh_open_box.yaml:4:17: error: mesh 'open_box.obj' of type 'thing' is not a closed surface" validate ${bad}/mesh_open_box.yaml)
cli_test(run_mesh_open 2 "mesh_open_box.yaml:4:17: error: mesh 'open_box.obj' of type 'thing' is not a closed surface" run ${bad}/mesh_open_box.yaml)
cli_test(validate_mesh_zero_volume 2 "mesh_zero_volume.yaml:4:17: error: mesh 'zero_volume.obj' of type 'thing' encloses no volume" validate ${bad}/mesh_zero_volume.yaml)
cli_test(validate_mesh_nan 2 "mesh_nan_vertex.yaml:4:17: error: mesh '.*nan_vertex.obj' has a vertex that is not a finite number \\(vertex 4: 0, 0, nan\\)" validate ${bad}/mesh_nan_vertex.yaml --no-physics)
cli_test(validate_inward_cradle 0 "^ok$" validate ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/inward_cradle.yaml)
cli_test(validate_unclosed_flow 2 "unclosed_flow.yaml:8:5: error: malformed YAML: this '{' is never closed" validate ${bad}/unclosed_flow.yaml)
cli_test(validate_self_reference 2 "self_reference.yaml:4:12: error: 'blueprint' names this world file itself" validate ${bad}/self_reference.yaml)
cli_test(validate_wrong_type 2 "wrong_type.yaml:3:39: error: expected a number for 'mass'" validate ${bad}/wrong_type.yaml)
cli_test(validate_cycle 2 "cycle.yaml:5:52: error: dependency cycle in Gp: a -> b -> a" validate ${bad}/cycle.yaml)
cli_test(validate_unknown_ref 2 "unknown_ref.yaml:5:72: error: unknown part id 'b9' in 'access_from'" validate ${bad}/unknown_ref.yaml)
cli_test(validate_malformed 2 "malformed.yaml:[0-9]+:[0-9]+: error: malformed YAML" validate ${bad}/malformed.yaml)
cli_test(validate_unreachable 1 "unreachable: island" validate ${bad}/unreachable.yaml)
cli_test(inspect_tower 0 "b0 +unplaced +1 +1 +0.5 +0 +0.53125 +yes" inspect ${examples}/tower3.yaml)
add_test(NAME cli.run_movie COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/movie_check.sh ${cli} ${examples}/hallway_world.yaml)
cli_test(run_bad_camera 2 "--camera must be X,Y,Z in metres, got '1,2'" run ${examples}/tower3.yaml --frames frames_bad --camera 1,2)
cli_test(run_bad_fov 2 "--fov must be a number in \\[5, 150\\], got '200'" run ${examples}/tower3.yaml --movie bad.mp4 --fov 200)
add_test(NAME cli.movie_without_ffmpeg COMMAND ${expect} 2 "--movie needs ffmpeg, which is not installed"
  /usr/bin/env PATH=/nonexistent ${cli} run ${examples}/tower3.yaml --movie never.mp4)
cli_test(render_unknown_part 2 "unknown_part_log.csv:4:1: error: part 'h9' is not in the world's blueprint" render ${bad}/unknown_part_log.csv --world ${examples}/hallway_world.yaml --frames frames_bad)
cli_test(render_needs_output 2 "needs --frames DIR and/or --movie" render ${examples}/hallway_world.yaml)
cli_test(generate_unknown 2 "unknown world 'glider'" generate glider)
cli_test(generate_hallway_narrower_than_the_box 2 "the hallway \\(0.5 m\\) is narrower than the box \\(1 m\\)"
         generate solid-box --size 5 --hallway-width 0.5)
cli_test(generate_box_too_large 2 "a box is at most 16 blocks wide" generate solid-box --size 40)
cli_test(derive_diff_names_the_edges_it_adds 1 "\\+ needs plank <- left: it rests on it"
         derive ${CMAKE_SOURCE_DIR}/tests/data/worlds/posts_and_plank.yaml --diff)
cli_test(derive_writes_a_blueprint 0 "needs: \\[left, right\\]" derive ${CMAKE_SOURCE_DIR}/tests/data/worlds/posts_and_plank.yaml)
cli_test(derive_missing_file 2 "error" derive ${CMAKE_SOURCE_DIR}/tests/data/worlds/no_such_world.yaml)
cli_test(generate_airplane_needs_output 2 "refers to mesh files: give --output FILE" generate airplane)
cli_test(partition_far_points 2 "far_points.csv:3:1: error: coordinate 1e300 is absurd \\(limit 10000 m\\)" partition --points ${bad}/far_points.csv --robots 2)
cli_test(partition_small 0 "hulls pairwise disjoint  yes" partition --random 60 --robots 3 --sets 2)
cli_test(sweep_list 0 "^15 assembly 2 delivery 2 seed 2 uniform$" sweep ${examples}/hallway_world.yaml --assembly 1-2 --delivery 1-2 --seeds 1-2 --orderings mass,uniform --list)
cli_test(sweep_index 0 "^13: hallway-world: complete 5/5 parts .*\\(2 assembly, 1 delivery, seed 2, uniform ordering, paper controller\\), 0 violations" sweep ${examples}/hallway_world.yaml --assembly 1-2 --delivery 1-2 --seeds 1-2 --orderings mass,uniform --index 13)
cli_test(sweep_bad_range 2 "--seeds must be N or A-B" sweep ${examples}/hallway_world.yaml --seeds 1..3)

# A controller written outside the library (docs/CONTROLLERS.md), built and run.
add_executable(controller_example ${PROJECT_SOURCE_DIR}/docs/controller_example.cc)
target_link_libraries(controller_example PRIVATE cobuild::engine cobuild::controller cobuild::models)
add_test(NAME docs.controller_example COMMAND ${expect} 0 "hallway-world: complete 5/5 parts .*nearest-first controller.*, 0 violations"
  $<TARGET_FILE:controller_example> ${examples}/hallway_world.yaml)

# The engine never executes the impossible: a part behind four walls is left
# unplaced, and the run says who is stuck (exit 1).
cli_test(run_walled_in 1 "walled-in: STUCK 2/3 parts .*paper controller" run ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/walled_in.yaml)
cli_test(run_walled_in_stuck_detail 1 "stuck: a[0-9] at .* wants to place boxed: no way to place boxed" run ${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/walled_in.yaml)
cli_test(run_centralized 0 "tower-3: complete 3/3 parts .*centralized controller.*, 0 violations" run ${examples}/tower3.yaml --controller centralized)
cli_test(run_unknown_controller 2 "--controller must be one of centralized, paper, got 'swarm'" run ${examples}/tower3.yaml --controller swarm)
cli_test(run_world_unknown_controller 2 "unknown_controller.yaml:3:20: error: unknown controller 'swarm' \\(known: centralized, paper\\)" run ${bad}/unknown_controller.yaml)

# A downstream project against an installed copy (issue #19): cmake --install
# into a temporary prefix, find_package(cobuild), cobuild_add_stability_test;
# a support removed fails its tests naming the part, restored they pass.
add_test(NAME downstream.stability_tests
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/downstream/check.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/downstream)

# the loaders' fuzz harnesses, each replaying its seed corpus
add_subdirectory(fuzz)
