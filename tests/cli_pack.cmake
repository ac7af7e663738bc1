# graspack pack: the same command gives the same bytes whatever the thread
# count; bad input stops with exit code 2 and one line naming file and line,
# and leaves no output file behind.
# A fresh folder per run: graspack refuses to overwrite results without --force.
set(OUT ${OUT}/cli_pack)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)

set(common pack --class BR1,BR7 --problems 1-20 --algorithm all --margins none,gripper --reference --no-timing)
run(0 ${common} --jobs 1 --out ${OUT}/pack1.csv --trace ${OUT}/trace1.csv)
run(0 ${common} --jobs 2 --out ${OUT}/pack2.csv --trace ${OUT}/trace2.csv)
foreach(f pack trace)
  file(SHA256 ${OUT}/${f}1.csv a)
  file(SHA256 ${OUT}/${f}2.csv b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${f} CSV differs between --jobs 1 and --jobs 2")
  endif()
endforeach()
file(STRINGS ${OUT}/pack1.csv lines)
list(LENGTH lines n)
# 2 classes x 20 problems x 2 margins x (10 online + 2 reference) + header
if(NOT n EQUAL 961)
  message(FATAL_ERROR "expected 961 lines, got ${n}")
endif()

# An item larger than the tray: one line with file and line, exit 2, no output.
file(WRITE ${OUT}/big.csv "class,problem,stream_seed,seq,type,length_mm,width_mm,height_mm\nS,1,1,0,1,50,40,10\nS,1,1,1,2,120,90,10\n")
file(REMOVE ${OUT}/never.csv)
run(2 pack --stream ${OUT}/big.csv --tray 100x100 --out ${OUT}/never.csv)
if(NOT last_err MATCHES "big.csv:3: stream S problem 1 item 1: 120 x 90 mm does not fit the 100 x 100 mm tray")
  message(FATAL_ERROR "unexpected message: ${last_err}")
endif()
if(EXISTS ${OUT}/never.csv)
  message(FATAL_ERROR "a failed run left an output file")
endif()
# NaN and out-of-range flags.
run(2 pack --class BR1 --jaw-mm nan --out ${OUT}/never.csv)
run(2 pack --class BR1 --margins 8/x/0 --out ${OUT}/never.csv)
run(2 pack --class BR1 --algorithm bestfit --out ${OUT}/never.csv)
run(2 pack --class BR1 --jobs -1 --out ${OUT}/never.csv)
run(2 pack --stream ${OUT}/big.csv --tray 100 --out ${OUT}/never.csv)
