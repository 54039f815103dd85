# gen-data end to end on a tiny run (2 scenes, 1 execution each, 2 shards): the same command gives
# byte-identical shards whether the shards run in parallel (--jobs 2) or one by one (--shard I/K,
# as a job array runs them); an interrupted run leaves no shard file and the same command then
# finishes it identically; merge-data accepts the complete run and rejects a truncated, a
# duplicated and a foreign (other seed) shard with exit 2; data-stats plots figures 8 and 9;
# label-noise refuses data without --repeats and reads a run with them.
function(run code)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${code})
    message(FATAL_ERROR "`shelfplan ${ARGN}` exited ${rc}, expected ${code}\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
  set(last_err "${err}" PARENT_SCOPE)
endfunction()
function(expect_same dir_a dir_b)
  foreach(f shard-00000-of-00002.h5 shard-00001-of-00002.h5)
    file(SHA256 ${dir_a}/${f} ha)
    file(SHA256 ${dir_b}/${f} hb)
    if(NOT ha STREQUAL hb)
      message(FATAL_ERROR "${dir_a}/${f} and ${dir_b}/${f} differ: the same run is not reproducible")
    endif()
  endforeach()
endfunction()

set(W ${OUT}/gen_data_test)
file(REMOVE_RECURSE ${W})
set(RUN --scenes 2 --seed 11 --per-scene 1 --shards 2 --quiet)

run(0 gen-data --out ${W}/a ${RUN} --jobs 2)
run(0 gen-data --out ${W}/b --scenes 2 --seed 11 --per-scene 1 --shard 0/2 --quiet)
run(0 gen-data --out ${W}/b --scenes 2 --seed 11 --per-scene 1 --shard 1/2 --quiet)
expect_same(${W}/a ${W}/b)

# Interrupted (killed by the timeout) and resumed with the same command.
execute_process(COMMAND ${EXE} gen-data --out ${W}/c ${RUN} TIMEOUT 2 RESULT_VARIABLE rc)
file(GLOB partial ${W}/c/shard-*.h5)
foreach(f ${partial})  # a shard that is there must be complete
  run(0 data-stats ${W}/c --quiet)
endforeach()
run(0 gen-data --out ${W}/c ${RUN})
expect_same(${W}/a ${W}/c)
file(GLOB leftovers ${W}/c/.shard-*)
if(leftovers)
  message(FATAL_ERROR "temporary files left behind: ${leftovers}")
endif()
# Running it again finds everything done.
run(0 gen-data --out ${W}/c ${RUN})
if(NOT last_out MATCHES "0 shards made, 2 already complete")
  message(FATAL_ERROR "a complete run was not recognised:\n${last_out}")
endif()

run(0 merge-data ${W}/a --quiet)
if(NOT EXISTS ${W}/a/index.json)
  message(FATAL_ERROR "merge-data wrote no index")
endif()

file(COPY ${W}/a/ DESTINATION ${W}/truncated)
file(REMOVE ${W}/truncated/index.json)
execute_process(COMMAND head -c 2000 ${W}/a/shard-00001-of-00002.h5
                OUTPUT_FILE ${W}/truncated/shard-00001-of-00002.h5)
run(2 merge-data ${W}/truncated)
if(NOT last_err MATCHES "corrupt: .*shard-00001-of-00002.h5" OR EXISTS ${W}/truncated/index.json)
  message(FATAL_ERROR "truncated shard not reported as corrupt:\n${last_err}")
endif()

file(COPY ${W}/a/ DESTINATION ${W}/duplicated)
file(REMOVE ${W}/duplicated/index.json)
file(COPY_FILE ${W}/a/shard-00000-of-00002.h5 ${W}/duplicated/shard-00001-of-00002.h5)
run(2 merge-data ${W}/duplicated)
if(NOT last_err MATCHES "duplicated: scene 0")
  message(FATAL_ERROR "duplicated shard not reported:\n${last_err}")
endif()

file(COPY ${W}/a/shard-00000-of-00002.h5 DESTINATION ${W}/foreign)
run(0 gen-data --out ${W}/foreign --scenes 2 --seed 12 --per-scene 1 --shard 1/2 --quiet)
run(2 merge-data ${W}/foreign)
if(NOT last_err MATCHES "seed 12, other shards have 11")
  message(FATAL_ERROR "shard of another seed not reported:\n${last_err}")
endif()
# gen-data itself refuses to resume into a directory of another run.
run(2 gen-data --out ${W}/a --scenes 2 --seed 12 --per-scene 1 --shards 2 --quiet)

run(0 data-stats ${W}/a --png ${W}/png --quiet)
foreach(f fig8_success_add.png fig9_add_histograms.png)
  if(NOT EXISTS ${W}/png/${f})
    message(FATAL_ERROR "data-stats wrote no ${f}")
  endif()
endforeach()

# Repeats (label repeatability): a run without them is refused by label-noise (exit 2), and
# resuming it with them is another run; a run with them is read back.
run(2 label-noise ${W}/a --quiet)
if(NOT last_err MATCHES "repeat_labels: no repeat labels")
  message(FATAL_ERROR "label-noise accepted data without repeats:\n${last_err}")
endif()
run(2 gen-data --out ${W}/a ${RUN} --repeats 1)
run(0 gen-data --out ${W}/r ${RUN} --repeats 1 --jobs 2)
run(0 label-noise ${W}/r --quiet --json ${W}/r.json)
if(NOT last_out MATCHES "each run 1 \\+ 1 times" OR NOT EXISTS ${W}/r.json)
  message(FATAL_ERROR "label-noise did not read the repeats:\n${last_out}")
endif()
file(REMOVE_RECURSE ${W})
