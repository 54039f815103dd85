# `shelfplan params` -> `shelfplan execute --params` round trip on the pick-and-place task: the
# parameter file lists HFVC and pick-and-place records, one of each executes by index (exit 0
# or 1, never bad input), and execute reports the record's label, type and subgoal. Bad input
# is exit 2 with nothing written.
cmake_policy(SET CMP0054 NEW)  # quoted strings in if() are strings
set(json ${OUT}/shelfplan_params.json)
set(task ${SRC}/problems/tasks/middle_pick_place.yaml)
file(REMOVE ${json})
execute_process(COMMAND ${EXE} params ${task} --json ${json} --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "params exited ${rc}\n${out}\n${err}")
endif()
foreach(word "by type" "filtered" "ms per call")
  if(NOT out MATCHES "${word}")
    message(FATAL_ERROR "params output lacks '${word}'\n${out}")
  endif()
endforeach()
# --goal: the task's goal as the planner's extra placement, and what became of it (this task's
# goal is in the middle of an open shelf: a grasp reaches it).
execute_process(COMMAND ${EXE} params ${task} --skill pick-place --goal --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE gout ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT gout MATCHES "goal +placement kept with [0-9]+ grasp")
  message(FATAL_ERROR "params --goal exited ${rc}\n${gout}\n${err}")
endif()
file(READ ${json} doc)
string(JSON n LENGTH "${doc}" parameters)
set(k_hfvc -1)
set(k_pp -1)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON skill GET "${doc}" parameters ${i} skill)
  string(JSON type GET "${doc}" parameters ${i} type)
  # A push: this standing sugar box's top slides all need more press than the hand's 40 N cap
  # and are refused (SkillOptions::refuse_start_press_above_cap).
  if(skill STREQUAL "hfvc" AND k_hfvc EQUAL -1 AND type MATCHES "_push$")
    set(k_hfvc ${i})
  elseif(skill STREQUAL "pick_place" AND k_pp EQUAL -1)
    set(k_pp ${i})
  endif()
endforeach()
if(k_hfvc EQUAL -1 OR k_pp EQUAL -1)
  message(FATAL_ERROR "no push HFVC (${k_hfvc}) or pick-and-place (${k_pp}) record in ${json}")
endif()
foreach(k ${k_hfvc} ${k_pp})
  set(res ${OUT}/shelfplan_params_execute_${k}.json)
  execute_process(COMMAND ${EXE} execute ${task} --params ${json} --param ${k} --json ${res}
                  --quiet RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT (rc EQUAL 0 OR rc EQUAL 1))
    message(FATAL_ERROR "execute --param ${k} exited ${rc}\n${out}\n${err}")
  endif()
  file(READ ${res} r)
  string(JSON label GET "${doc}" parameters ${k} label)
  string(JSON type GET "${doc}" parameters ${k} type)
  string(JSON rlabel GET "${r}" label)
  string(JSON rtype GET "${r}" parameter_type)
  if(NOT rlabel STREQUAL label OR NOT rtype STREQUAL type)
    message(FATAL_ERROR "execute ran '${rlabel}' (${rtype}), the file's record ${k} is '${label}' (${type})")
  endif()
  foreach(axis 0 1 2)
    string(JSON a GET "${doc}" parameters ${k} subgoal position ${axis})
    string(JSON b GET "${r}" subgoal position ${axis})
    if(NOT a STREQUAL b)
      message(FATAL_ERROR "record ${k}: subgoal position[${axis}] ${a} in the file, ${b} executed")
    endif()
  endforeach()
  file(REMOVE ${res})
endforeach()
# Bad input: a record index out of range, a skill that contradicts the record, an unknown skill.
foreach(args "execute;${task};--params;${json};--param;${n}"
             "execute;${task};--params;${json};--param;${k_pp};--skill;hfvc"
             "params;${task};--skill;push"
             "params;/nonexistent/task.yaml;--json;${OUT}/shelfplan_params_bad.json")
  execute_process(COMMAND ${EXE} ${args} --quiet RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "`shelfplan ${args}` exited ${rc}, expected 2\n${err}")
  endif()
endforeach()
if(EXISTS ${OUT}/shelfplan_params_bad.json)
  message(FATAL_ERROR "params wrote a JSON file for bad input")
endif()
file(REMOVE ${json})
