# `shelfplan calibrate RUNS`: fits on the executed HFVC actions of the run records (pick-and-
# places and unexecuted attempts left out), refuses a directory without records and records of
# an already calibrated run (exit 2, naming the file), and reports too few actions as a status
# (exit 1).
cmake_policy(SET CMP0054 NEW)
set(dir ${OUT}/calibrate_runs)
file(REMOVE_RECURSE ${dir} ${OUT}/calibrate_empty)
file(MAKE_DIRECTORY ${dir} ${OUT}/calibrate_empty)
# 40 HFVC actions: predicted 0.2 satisfied 1 in 2, predicted 0.6 satisfied 9 in 10 (the model
# underconfident), plus a pick-and-place and a refused HFVC attempt that must not count.
set(actions "")
foreach(i RANGE 1 40)
  math(EXPR low "${i} % 2")
  math(EXPR tenth "${i} % 10")
  if(i LESS_EQUAL 20)
    set(p 0.2)
    if(low EQUAL 0)
      set(ok true)
    else()
      set(ok false)
    endif()
  else()
    set(p 0.6)
    if(tenth EQUAL 0)
      set(ok false)
    else()
      set(ok true)
    endif()
  endif()
  string(APPEND actions "{\"skill\":\"hfvc\",\"executed\":true,\"predicted_p\":${p},\"preconditions_satisfied\":${ok}},")
endforeach()
string(APPEND actions "{\"skill\":\"pick_place\",\"executed\":true,\"predicted_p\":1,\"preconditions_satisfied\":false},")
string(APPEND actions "{\"skill\":\"hfvc\",\"executed\":false,\"predicted_p\":0.9,\"preconditions_satisfied\":false}")
file(WRITE ${dir}/task_000__ours.json "{\"p_calibration\":[1.0,0.0],\"actions\":[${actions}]}")
execute_process(COMMAND ${EXE} calibrate ${dir} --quiet --json ${OUT}/calibrate.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--p-calibration")
  message(FATAL_ERROR "calibrate exited ${rc}\n${out}\n${err}")
endif()
file(READ ${OUT}/calibrate.json doc)
string(JSON samples GET "${doc}" samples)
string(JSON satisfied GET "${doc}" satisfied)
string(JSON offset GET "${doc}" p_calibration 1)
if(NOT samples EQUAL 40 OR NOT satisfied EQUAL 28 OR offset LESS_EQUAL 0)
  message(FATAL_ERROR "calibrate: ${samples} samples (40), ${satisfied} satisfied (28), offset ${offset} (> 0: the p are raised)")
endif()

execute_process(COMMAND ${EXE} calibrate ${OUT}/calibrate_empty --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no run records")
  message(FATAL_ERROR "calibrate of an empty directory exited ${rc}\n${err}")
endif()

file(WRITE ${dir}/task_001__ours.json "{\"p_calibration\":[2.0,0.0],\"actions\":[]}")
execute_process(COMMAND ${EXE} calibrate ${dir} --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "task_001__ours.json" OR NOT err MATCHES "p_calibration")
  message(FATAL_ERROR "calibrate of a calibrated record exited ${rc}\n${err}")
endif()

file(REMOVE ${dir}/task_001__ours.json)
file(WRITE ${dir}/task_000__ours.json "{\"actions\":[{\"skill\":\"hfvc\",\"executed\":true,\"predicted_p\":0.5,\"preconditions_satisfied\":true}]}")
execute_process(COMMAND ${EXE} calibrate ${dir} --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT out MATCHES "too_few_samples")
  message(FATAL_ERROR "calibrate of one action exited ${rc}\n${out}\n${err}")
endif()
