# `shelfplan execute --topple-follow-fraction --topple-rotation-stiffness` on problems/tasks/slab_topple.yaml:
# its first front topple lays the slab on its face with the defaults (the hand following half the
# turn at 10 N m/rad: exit 0, satisfied, up axis at the subgoal's) and leaves it standing with the
# reference's settings (the hand followed to the end at 300 N m/rad: exit 1). A fraction outside
# [0.05, 1] is bad input (exit 2).
cmake_policy(SET CMP0054 NEW)
set(task ${SRC}/problems/tasks/slab_topple.yaml)
set(json ${OUT}/shelfplan_topple_params.json)
execute_process(COMMAND ${EXE} params ${task} --skill hfvc --json ${json} --quiet
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "params exited ${rc}\n${err}")
endif()
file(READ ${json} doc)
string(JSON n LENGTH "${doc}" parameters)
math(EXPR last "${n} - 1")
set(k -1)
foreach(i RANGE ${last})
  string(JSON type GET "${doc}" parameters ${i} type)
  if(k EQUAL -1 AND type STREQUAL "front_topple")
    set(k ${i})
  endif()
endforeach()
if(k EQUAL -1)
  message(FATAL_ERROR "no front_topple record in ${json}")
endif()
set(res ${OUT}/shelfplan_topple_reference.json)
execute_process(COMMAND ${EXE} execute ${task} --params ${json} --param ${k} --json ${res} --quiet
                --topple-follow-fraction 1 --topple-rotation-stiffness 300
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "execute --param ${k} --topple-follow-fraction 1 --topple-rotation-stiffness 300 exited ${rc} (expected 1)\n${err}")
endif()
set(res ${OUT}/shelfplan_topple_default.json)
execute_process(COMMAND ${EXE} execute ${task} --params ${json} --param ${k} --json ${res} --quiet
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
file(READ ${res} r)
string(JSON sat GET "${r}" preconditions_satisfied)
string(JSON up GET "${r}" up_axis_angle_rad)
if(NOT rc EQUAL 0 OR NOT sat STREQUAL "ON" OR up GREATER 0.1)
  message(FATAL_ERROR "execute --param ${k} with the defaults: exit ${rc}, satisfied ${sat}, up axis ${up} rad\n${err}")
endif()
execute_process(COMMAND ${EXE} execute ${task} --params ${json} --param ${k} --quiet
                --topple-follow-fraction 2 RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "--topple-follow-fraction 2 exited ${rc} (expected 2)")
endif()
