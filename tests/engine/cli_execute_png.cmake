# `shelfplan execute --png DIR` on the top-contact slide along the wall (top_slide_wall.yaml): it
# succeeds, writes PNG frames (signature) of a plausible size; a directory that cannot be made is bad input.
set(dir ${OUT}/shelfplan_execute_png)
file(REMOVE_RECURSE ${dir})
execute_process(COMMAND ${EXE} execute ${SRC}/problems/tasks/top_slide_wall.yaml --skill hfvc --param 1
                --params ${SRC}/problems/execute/demo_hfvc.yaml --png ${dir} --png-period 1.0 --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "execute --png exited ${rc}\n${out}\n${err}")
endif()
file(GLOB frames ${dir}/frame_*.png)
list(LENGTH frames n)
if(n LESS 10)  # one per simulated second of a ~12 s execution, plus the last state
  message(FATAL_ERROR "only ${n} frames in ${dir}\n${out}")
endif()
foreach(f IN LISTS frames)
  file(READ ${f} head LIMIT 8 HEX)
  if(NOT head STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${f} is not a PNG (starts with ${head})")
  endif()
  file(SIZE ${f} size)
  if(size LESS 5000)  # 640 x 240 RGB; a blank image compresses to well under this
    message(FATAL_ERROR "${f} is only ${size} bytes")
  endif()
endforeach()
file(REMOVE_RECURSE ${dir})
execute_process(COMMAND ${EXE} execute ${SRC}/problems/tasks/top_slide_wall.yaml --skill hfvc --param 1
                --params ${SRC}/problems/execute/demo_hfvc.yaml --png /proc/no/such/dir --quiet
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "execute --png into an impossible directory exited ${rc}, expected 2")
endif()
