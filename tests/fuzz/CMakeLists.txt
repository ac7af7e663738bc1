# libFuzzer targets, one per input reader (preset `fuzz`, clang). Each accepts
# exactly the errors a user may see (io::InputError, std::invalid_argument);
# any other exception, crash, leak or sanitizer report is a finding.
# Seed corpora: tests/fuzz/corpus/<target>/. Run: scripts/fuzz [seconds].
function(graspack_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} graspack_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
graspack_fuzzer(fuzz_thpack graspack::instances)
graspack_fuzzer(fuzz_stream_csv graspack::instances)
graspack_fuzzer(fuzz_trace_csv graspack::packing)
graspack_fuzzer(fuzz_scene graspack::vision)
graspack_fuzzer(fuzz_image graspack::vision)
graspack_fuzzer(fuzz_experiment graspack_experiment)
