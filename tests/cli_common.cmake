# Shared by the CLI tests: run graspack and expect an exit code; the output
# and error text are left in last_out and last_err.
function(run expect_rc)
  execute_process(COMMAND ${GP} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "graspack ${ARGN}: expected exit ${expect_rc}, got ${rc}: ${out} ${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
  set(last_err "${err}" PARENT_SCOPE)
endfunction()
