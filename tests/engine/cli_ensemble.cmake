# `shelfplan ensemble`: two copies of the shipped model make a two-member file that every
# --model option loads (bench-model scores with it); a full and a dyn model are no ensemble
# (exit 2, nothing written).
cmake_policy(SET CMP0054 NEW)
set(dir ${OUT}/shelfplan_cli_ensemble)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
set(full ${SRC}/models/hfvc_precondition.spm)
execute_process(COMMAND ${EXE} ensemble ${full} ${full} --out ${dir}/two.spm --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "2 members, variant full, threshold 0\\.[0-9]+")
  message(FATAL_ERROR "ensemble exited ${rc}\n${out}\n${err}")
endif()
execute_process(COMMAND ${EXE} bench-model --model ${dir}/two.spm --repeat 3 --batches 8 --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bench-model with the ensemble exited ${rc}\n${out}\n${err}")
endif()
execute_process(COMMAND ${EXE} ensemble ${full} ${SRC}/models/hfvc_dyn.spm --out ${dir}/mixed.spm
                --quiet RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "full and dyn" OR EXISTS ${dir}/mixed.spm)
  message(FATAL_ERROR "a full and a dyn model: exit ${rc}, expected 2 and no file\n${err}")
endif()
