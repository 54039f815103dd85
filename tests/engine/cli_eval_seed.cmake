# `shelfplan eval --seed S` runs every worker with seed S (recorded in each run's JSON), and
# without --seed each worker keeps its task file's seed; `--failure-cost` and
# `--stable-pose-penalty`, `--p-calibration`, `--failure-penalty` and `--stop-depth-limited` reach
# the workers too. One task (the demo), method no-pc: a few
# seconds per eval.
cmake_policy(SET CMP0054 NEW)
set(suite ${OUT}/eval_seed_suite)
file(REMOVE_RECURSE ${suite} ${OUT}/eval_seed_runs_task ${OUT}/eval_seed_runs_5)
file(MAKE_DIRECTORY ${suite})
file(COPY ${SRC}/problems/tasks/demo.yaml DESTINATION ${suite})
function(run_eval runs)
  execute_process(COMMAND ${EXE} eval ${suite} --methods no-pc --jobs 1 --runs ${runs} --quiet
                          ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc GREATER 1)
    message(FATAL_ERROR "eval ${ARGN} exited ${rc}\n${out}\n${err}")
  endif()
  file(GLOB records ${runs}/*.json)
  list(LENGTH records n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "eval ${ARGN}: ${n} run records in ${runs}, expected 1")
  endif()
  file(READ ${records} doc)
  string(JSON seed GET "${doc}" seed)
  string(JSON cost GET "${doc}" failure_cost)
  string(JSON penalty GET "${doc}" stable_pose_penalty)
  string(JSON scale GET "${doc}" p_calibration 0)
  string(JSON fpen GET "${doc}" failure_penalty)
  string(JSON commit GET "${doc}" commit_when_depth_limited)
  set(commit ${commit} PARENT_SCOPE)
  set(scale ${scale} PARENT_SCOPE)
  set(fpen ${fpen} PARENT_SCOPE)
  set(seed ${seed} PARENT_SCOPE)
  set(cost ${cost} PARENT_SCOPE)
  set(penalty ${penalty} PARENT_SCOPE)
endfunction()
run_eval(${OUT}/eval_seed_runs_task)
if(NOT seed EQUAL 3 OR NOT cost STREQUAL "reference" OR NOT penalty EQUAL 1 OR NOT commit)
  message(FATAL_ERROR "without --seed the worker ran with seed ${seed} (task file: 3), cost ${cost}, stable-pose penalty ${penalty}")
endif()
run_eval(${OUT}/eval_seed_runs_5 --seed 5 --failure-cost stay-put --stable-pose-penalty 0
         --p-calibration 1.5,0.25 --failure-penalty 0.5 --stop-depth-limited)
if(NOT seed EQUAL 5 OR NOT cost STREQUAL "stay-put" OR NOT penalty EQUAL 0 OR NOT scale EQUAL 1.5
   OR NOT fpen EQUAL 0.5 OR commit)
  message(FATAL_ERROR "eval --seed 5 --failure-cost stay-put --stable-pose-penalty 0 --stop-depth-limited: the worker ran with seed ${seed}, cost ${cost}, stable-pose penalty ${penalty}, commit ${commit}")
endif()
