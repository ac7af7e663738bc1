# The streams stored under instances/ are exactly what graspack writes with the
# default seed (instances/README.md says how they were made).
# A fresh folder per run: graspack refuses to overwrite results without --force.
set(OUT ${OUT}/cli_streams)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
foreach(c 1 2 3 4 5 6 7)
  execute_process(COMMAND ${GP} generate --class BR${c} --stream --out ${OUT}/BR${c}.csv RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "graspack generate failed: ${rc}")
  endif()
  file(SHA256 ${OUT}/BR${c}.csv mine)
  file(SHA256 ${SRC}/instances/streams/BR${c}.csv stored)
  if(NOT mine STREQUAL stored)
    message(FATAL_ERROR "instances/streams/BR${c}.csv is stale: regenerate with `graspack paper`")
  endif()
endforeach()
