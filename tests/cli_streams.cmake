# The streams stored under instances/ are exactly what `graspack paper` writes
# with the default seed (instances/README.md says how they were made).
execute_process(COMMAND ${GP} paper --instances ${OUT}/paper-instances RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "graspack paper failed: ${rc}")
endif()
foreach(c 1 2 3 4 5 6 7)
  file(SHA256 ${OUT}/paper-instances/streams/BR${c}.csv mine)
  file(SHA256 ${SRC}/instances/streams/BR${c}.csv stored)
  if(NOT mine STREQUAL stored)
    message(FATAL_ERROR "instances/streams/BR${c}.csv is stale: regenerate with `graspack paper`")
  endif()
endforeach()
