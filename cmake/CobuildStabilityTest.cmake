# cobuild_add_stability_test(NAME WORLD world.yaml [BASELINE file.yaml]
#                            [ROBOTS assembly delivery] [SEEDS s ...])
# registers CTest tests that fail when a change makes a part fall, shuts a
# part in, drops a needed dependency or changes how the build goes:
#   NAME.validate         cobuild validate WORLD (JUnit: a case per part)
#   NAME.run.seedS        cobuild run WORLD --seed S for each seed (default 1)
#                         with the robots given (default: the world's); with
#                         BASELINE, compared with that baseline (a file made by
#                         `cobuild run WORLD --save-baseline FILE`; for several
#                         seeds, save it with --baseline-level completion)
# Each writes JUnit XML to ${CMAKE_BINARY_DIR}/cobuild-junit/NAME.*.xml, and
# a failing run also clips of its collapses to cobuild-junit/NAME.run.seedS.clips/
# (docs/CI.md keeps them as artifacts).
function(cobuild_add_stability_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "WORLD;BASELINE" "ROBOTS;SEEDS")
  if(NOT arg_WORLD)
    message(FATAL_ERROR "cobuild_add_stability_test(${name}): WORLD is required")
  endif()
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "cobuild_add_stability_test(${name}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  get_filename_component(world "${arg_WORLD}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  set(out "${CMAKE_BINARY_DIR}/cobuild-junit")
  file(MAKE_DIRECTORY "${out}")
  add_test(NAME ${name}.validate COMMAND cobuild::cobuild validate "${world}" --junit "${out}/${name}.validate.xml")
  set(robots "")
  if(arg_ROBOTS)
    list(LENGTH arg_ROBOTS n)
    if(NOT n EQUAL 2)
      message(FATAL_ERROR "cobuild_add_stability_test(${name}): ROBOTS takes two numbers, assembly and delivery")
    endif()
    list(GET arg_ROBOTS 0 assembly)
    list(GET arg_ROBOTS 1 delivery)
    set(robots --assembly ${assembly} --delivery ${delivery})
  endif()
  if(NOT arg_SEEDS)
    set(arg_SEEDS 1)
  endif()
  set(baseline "")
  if(arg_BASELINE)
    get_filename_component(file "${arg_BASELINE}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    set(baseline --baseline "${file}")
  endif()
  foreach(seed IN LISTS arg_SEEDS)
    set(test ${name}.run.seed${seed})
    add_test(NAME ${test} COMMAND cobuild::cobuild run "${world}" ${robots} --seed ${seed} ${baseline}
      --junit "${out}/${test}.xml" --failure-movies "${out}/${test}.clips")
  endforeach()
endfunction()
