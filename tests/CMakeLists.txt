include(GoogleTest)

# Labels: `ctest -L quick` (well under 30 s) for the edit-compile-test loop;
# CI runs everything. The slow ones are property sweeps and end-to-end runs.
set(GRASPACK_SLOW_GTESTS
    "Validator.EveryPackerLayoutOnTenThousandRandomStreamsIsValid:Validator.NoLayoutBeatsTheKnapsackBoundAndItIsNeverLooserThanTheAreaLp:Modeller.SeamBulgeFindsTheTopOfOverlappingObjectsMoreOftenThanSolidityAlone")
set(GRASPACK_SLOW_CLI_TESTS cli.misuse cli.shard_merge cli.resume_after_kill cli.install_and_consume cli.examples
    cli.validate_100k results.reproduce)

function(graspack_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main graspack_warnings)
  target_compile_definitions(${name} PRIVATE GRASPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} TEST_FILTER "-${GRASPACK_SLOW_GTESTS}" PROPERTIES LABELS quick DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(${name} TEST_FILTER "${GRASPACK_SLOW_GTESTS}" PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)
endfunction()

graspack_test(io_test SOURCES io_test.cpp DEPS graspack::io)
graspack_test(instances_test SOURCES instances_test.cpp DEPS graspack::instances)
graspack_test(stream_property_test SOURCES stream_property_test.cpp DEPS graspack::instances rapidcheck rapidcheck_gtest)

# The command line as a user meets it: exit codes and one-line errors.
set(GP $<TARGET_FILE:graspack>)
add_test(NAME cli.help COMMAND ${GP} --help)
add_test(NAME cli.generate_help COMMAND ${GP} generate --help)
set_tests_properties(cli.generate_help PROPERTIES PASS_REGULAR_EXPRESSION "--stream-seed")
add_test(NAME cli.generate_matches_published
         COMMAND ${CMAKE_COMMAND} -DGP=${GP} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_generate.cmake)
add_test(NAME cli.stored_streams_are_current
         COMMAND ${CMAKE_COMMAND} -DGP=${GP} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_streams.cmake)
graspack_test(packing_test SOURCES packing_test.cpp DEPS graspack::packing graspack::instances)
graspack_test(objective_test SOURCES objective_test.cpp DEPS graspack::packing graspack::validation)
graspack_test(lookahead_test SOURCES lookahead_test.cpp DEPS graspack::packing graspack::validation graspack::instances)
graspack_test(exact_layout_test SOURCES exact_layout_test.cpp DEPS graspack::packing graspack::validation)
graspack_test(registry_test SOURCES registry_test.cpp DEPS graspack::packing graspack::grasp graspack::io)
add_test(NAME cli.pack COMMAND ${CMAKE_COMMAND} -DGP=${GP} -DOUT=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_pack.cmake)
graspack_test(validation_test SOURCES validation_test.cpp DEPS graspack::validation graspack::instances)
add_test(NAME cli.validate COMMAND ${CMAKE_COMMAND} -DGP=${GP} -DOUT=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_validate.cmake)
graspack_test(vision_test SOURCES vision_test.cpp DEPS graspack::vision graspack::instances)
graspack_test(photoreal_test SOURCES photoreal_test.cpp DEPS graspack::photoreal graspack::grasp)
graspack_test(grasp_test SOURCES grasp_test.cpp DEPS graspack::grasp)
graspack_test(evaluate_test SOURCES evaluate_test.cpp DEPS graspack::grasp)
graspack_test(executor_test SOURCES executor_test.cpp DEPS graspack::executor)
graspack_test(experiment_test SOURCES experiment_test.cpp DEPS graspack::experiment)
graspack_test(compare_test SOURCES compare_test.cpp DEPS graspack::experiment)
add_test(NAME cli.tidy_deterministic COMMAND ${CMAKE_COMMAND} -DGP=${GP} -DOUT=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_tidy.cmake)
# The regression on stored instances: a change that alters a layout or a grasp fails here.
add_test(NAME cli.regress COMMAND ${GP} regress WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Scale-out and crash safety: shards merge into the unsharded CSV; a SIGKILLed run resumes to the same bytes.
add_test(NAME cli.shard_merge COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_shard.sh ${GP})
add_test(NAME cli.resume_after_kill COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_resume.sh ${GP})
# The library as others use it: cmake --install + find_package(graspack) in an outside project.
add_test(NAME cli.install_and_consume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${GRASPACK_SANITIZE}
                 "${Python3_EXECUTABLE}")
# Bad input and misuse: exit 2, one line naming flag or file, nothing written.
# Test plugins (tests/plugins/): a good one, one that throws in a cell, and
# the broken kinds the loader must refuse. Headers only, like a small plugin.
foreach(p left_first throws taken_name other_abi no_entry)
  add_library(test_plugin_${p} MODULE plugins/${p}.cpp)
  target_link_libraries(test_plugin_${p} PRIVATE graspack::plugin)
  set_target_properties(test_plugin_${p} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins PREFIX "")
endforeach()
add_test(NAME cli.misuse COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_misuse.sh ${GP} ${CMAKE_CURRENT_BINARY_DIR}/plugins)
if(NOT GRASPACK_SANITIZE)
  # Long: every README and --help example as written (minutes: it reproduces
  # the paper once), and one exactly validated layout of 100,000 placements.
  add_test(NAME cli.examples COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_examples.py ${GP} ${PROJECT_SOURCE_DIR})
  add_test(NAME cli.validate_100k COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_validate_large.sh ${GP})
  # COST: started first, so the rest of the suite runs beside them (on a fresh
  # clone ctest has no timings yet and would start them last).
  set_tests_properties(cli.examples cli.validate_100k PROPERTIES TIMEOUT 3000 COST 1000)
endif()

if(GRASPACK_HAVE_PYTHON)
  # The Python module (tests/python, pytest under Debian's interpreter), also
  # against the CLI's CSVs, and the example script.
  add_test(NAME python.pytest COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GRASPACK_BIN=$<TARGET_FILE:graspack>;GRASPACK_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
  # The types: mypy --strict over the package (its stubs), examples/ and these tests.
  add_test(NAME python.mypy COMMAND ${Python3_EXECUTABLE} -m mypy --config-file ${PROJECT_SOURCE_DIR}/python/mypy.ini
                                    --cache-dir ${PROJECT_BINARY_DIR}/mypy_cache ${PROJECT_SOURCE_DIR}/python/graspack
                                    ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.mypy PROPERTIES ENVIRONMENT "MYPYPATH=${PROJECT_SOURCE_DIR}/python")
  # The tutorial notebook, run top to bottom by nbclient in Debian's ipykernel (its outputs stripped in git).
  add_test(NAME python.notebook COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py
                                        ${PROJECT_SOURCE_DIR}/examples/notebooks/tutorial.ipynb)
  set_tests_properties(python.notebook PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYDEVD_DISABLE_FILE_VALIDATION=1")
  # pip install . into a fresh virtual environment, offline; it imports, packs and runs the command.
  add_test(NAME python.pip_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_pip.sh ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
endif()

# The docs' generated parts (every --help, every experiment key, the
# registries, the committed summaries) are what the code prints today.
add_test(NAME docs.generated COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/docs.py ${GP} --check)

# Committed results are what the code writes: three experiments rerun in a
# scratch copy match results/ apart from timing (scripts/results.py --check
# reruns them all, the paper included, in about an hour).
if(NOT GRASPACK_SANITIZE)
  add_test(NAME results.reproduce COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/results.py ${GP} --check
                                          density policies modeller)
  set_tests_properties(results.reproduce PROPERTIES TIMEOUT 1800 COST 500)
endif()

# The code's shape: no function in src/ longer than a screen (80 lines).
if(NOT GRASPACK_SANITIZE)
  add_test(NAME code.function_length COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/long_functions)
endif()

get_property(_cli_tests DIRECTORY PROPERTY TESTS)
foreach(t IN LISTS _cli_tests)
  if(t IN_LIST GRASPACK_SLOW_CLI_TESTS)
    set_tests_properties(${t} PROPERTIES LABELS slow)
  else()
    set_tests_properties(${t} PROPERTIES LABELS quick)
  endif()
endforeach()

# The README's SLURM array script on a real one-node SLURM (tests/slurm/run.sh
# starts and stops munged, slurmctld and slurmd in a temporary folder), and
# its GNU parallel lines; skipped, with the reason in the output, where the
# daemons cannot run. Not in the sanitizer build: it tests the cluster path,
# not the code, and release covers it.
if(NOT GRASPACK_SANITIZE)
  add_test(NAME slurm.array_merge COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/run.sh ${GP} ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm.array_merge PROPERTIES LABELS "slurm;slow" SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL OFF)
endif()
