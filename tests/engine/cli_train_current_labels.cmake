# `shelfplan train --current-labels-only` on the shipped sets: data/repeats (gen-data behaviour
# 12) loses its topples and trains on the rest; data/test (behaviour 9, before every HFVC label
# changed at 11) has nothing left, which is bad input (exit 2), not an empty model.
set(model ${OUT}/shelfplan_current_labels.spm)
file(REMOVE ${model})
execute_process(COMMAND ${EXE} train --data ${SRC}/data/repeats --out ${model} --epochs 1
                --max-examples 64 --current-labels-only --threads 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "train --current-labels-only on data/repeats exited ${rc}\n${err}")
endif()
if(NOT err MATCHES "; ([1-9][0-9]*) examples with stale labels dropped")
  message(FATAL_ERROR "no stale topples dropped from data/repeats:\n${err}")
endif()
if(NOT EXISTS ${model})
  message(FATAL_ERROR "train wrote no ${model}")
endif()
execute_process(COMMAND ${EXE} train --data ${SRC}/data/test --out ${OUT}/shelfplan_none.spm
                --epochs 1 --current-labels-only --threads 1
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "too few HFVC examples")
  message(FATAL_ERROR "train --current-labels-only on data/test exited ${rc} (expected 2)\n${err}")
endif()
