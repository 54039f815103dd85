# Regression tests of issue 10 item 4: bad command-line values and bad files are exit 2 with a
# message naming the option or file:line:column: field, never a signal, a hang or exit 3; output
# paths are checked before the run, so a failing one leaves nothing written; bench-perception
# reports failed scenes with exit 1.
set(dir ${OUT}/shelfplan_cli_bad_input)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
set(task ${SRC}/problems/tasks/demo.yaml)
set(params ${SRC}/problems/execute/demo_hfvc.yaml)

# expect(CODE PATTERN args...): exit code CODE and PATTERN ("" = any) in stderr.
function(expect code pattern)
  execute_process(COMMAND ${EXE} ${ARGN} --quiet RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 120)
  if(NOT "${rc}" STREQUAL "${code}")
    message(FATAL_ERROR "`shelfplan ${ARGN}` exited ${rc}, expected ${code}\n${out}\n${err}")
  endif()
  if(NOT pattern STREQUAL "" AND NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "`shelfplan ${ARGN}`: stderr does not match '${pattern}':\n${err}")
  endif()
endfunction()

# NaN, infinities, huge and negative numbers, zero periods, signed seeds.
expect(2 "--noise" bench-perception --count 1 --noise nan)
expect(2 "--noise" bench-perception --count 1 --noise -0.001)
expect(2 "--noise" perceive ${task} --noise -1)
expect(2 "--noise" perceive ${task} --noise inf)
foreach(v nan inf 1e308 -0.01)
  expect(2 "--noise-position" execute ${task} --skill hfvc --param 1 --params ${params}
         --noise-position ${v})
endforeach()
expect(2 "--noise-rotation" execute ${task} --skill hfvc --param 1 --params ${params}
       --noise-rotation nan)
expect(2 "--png-period" execute ${task} --skill hfvc --param 1 --params ${params} --png ${dir}/png
       --png-period nan)
if(EXISTS ${dir}/png)
  message(FATAL_ERROR "--png-period nan created the PNG directory")
endif()
expect(2 "--synthesis-period" execute ${task} --skill hfvc --param 1 --params ${params}
       --synthesis-period 0)
expect(2 "--synthesis-period" bench-sim --executions 1 --synthesis-period 0)
expect(2 "--seed" perceive ${task} --seed -1)
expect(2 "--seed" solve ${task} --seed 18446744073709551616)
# A method whose model file is missing names the file and its option, and writes nothing.
expect(2 "missing_dyn.spm: --dyn-model" solve ${task} --method dyn --dyn-model
       ${dir}/missing_dyn.spm --json ${dir}/dyn.json)
if(EXISTS ${dir}/dyn.json)
  message(FATAL_ERROR "solve --method dyn without its model wrote --json")
endif()
expect(2 "--param" execute ${task} --skill hfvc --param -1 --params ${params})
expect(2 "--count" bench-perception --count nan)
# The frame's net (check_numeric_results) covers commands whose own checks let NaN through.
expect(2 "--noise: 'nan' is not a finite number" params ${task} --noise nan)
expect(2 "--pick-place-fraction: 'nan' is not a finite number" gen-data --out ${dir}/gd
       --scenes 1 --pick-place-fraction nan)
if(EXISTS ${dir}/gd)
  message(FATAL_ERROR "gen-data created its output directory for bad input")
endif()

# Every command validates --solver against the registry.
foreach(cmd "bench-sim --executions 1" "execute ${task} --skill hfvc --param 1 --params ${params}"
            "qp ${SRC}/problems/qp/small_lp.yaml" "hfvc ${SRC}/problems/hfvc/box_top_slide.yaml"
            "perceive ${task}" "solve ${task}")
  separate_arguments(args UNIX_COMMAND "${cmd}")
  expect(2 "unknown solver 'gurobi'" ${args} --solver gurobi)
endforeach()

# A directory (or a FIFO) given as an input file.
file(MAKE_DIRECTORY ${dir}/a_dir.yaml ${dir}/a_dir.qps)
expect(2 "a_dir.yaml: is a directory" solve ${dir}/a_dir.yaml)
expect(2 "a_dir.yaml: is a directory" hfvc ${dir}/a_dir.yaml)
expect(2 "a_dir.yaml: is a directory" qp ${dir}/a_dir.yaml)
expect(2 "a_dir.qps: is a directory" qp ${dir}/a_dir.qps)
expect(2 "a_dir.yaml: is a directory" execute ${task} --skill hfvc --param 0 --params ${dir}/a_dir.yaml)

# YAML: a repeated key and a second document.
file(READ ${task} demo)
file(WRITE ${dir}/dup.yaml "${demo}seed: 3\nseed: 4\n")
expect(2 "dup.yaml:[0-9]+:1: seed: duplicate key" solve ${dir}/dup.yaml)
file(WRITE ${dir}/two_docs.yaml "${demo}---\nname: other\n")
expect(2 "two_docs.yaml:[0-9]+:[0-9]+: .*second YAML document" solve ${dir}/two_docs.yaml)

# execute parameter files: contacts off the surface, subgoals outside the shelf.
file(WRITE ${dir}/off_surface.yaml
  "hfvc:\n  - contact: {point: [0.0, 0.2, 0.0], normal: [0, 1, 0]}\n    subgoal_offset: {position: [0.05, 0, 0]}\n")
expect(2 "off_surface.yaml:2:[0-9]+: hfvc\\[0\\].contact: not a contact on the object's surface"
       execute ${task} --skill hfvc --param 0 --params ${dir}/off_surface.yaml)
file(WRITE ${dir}/in_wall.yaml
  "hfvc:\n  - contact: {point: [0.0, 0.0425, 0.0], normal: [0, 1, 0]}\n    subgoal_offset: {position: [0, 0.05, 0]}\n")
expect(2 "in_wall.yaml:3:[0-9]+: hfvc\\[0\\].subgoal_offset: the subgoal is outside"
       execute ${SRC}/problems/tasks/gelatin_box_off_the_wall.yaml --skill hfvc --param 0
       --params ${dir}/in_wall.yaml)  # the gelatin box 1 mm from the left wall

# Outputs: a symbolic link or a device is refused and left as it is; a bad output is found
# before anything is written, also when another output was fine.
file(WRITE ${dir}/target.json "keep\n")
file(CREATE_LINK ${dir}/target.json ${dir}/link.json SYMBOLIC)
expect(2 "--json: exists and is a symbolic link" solvers --json ${dir}/link.json)
if(NOT IS_SYMLINK ${dir}/link.json)
  message(FATAL_ERROR "--json replaced the symbolic link")
endif()
file(READ ${dir}/target.json kept)
if(NOT kept STREQUAL "keep\n")
  message(FATAL_ERROR "--json wrote through the symbolic link")
endif()
expect(2 "--json: exists and is a character device" solvers --json /dev/null)
expect(2 "--json: exists and is a directory" solvers --json ${dir})
expect(2 "--json: directory '.*/missing' does not exist" solvers --json ${dir}/missing/x.json)
expect(2 "--json" perceive ${task} --ply ${dir}/cloud.ply --png ${dir}/png2
       --json ${dir}/missing/x.json)
foreach(f cloud.ply png2)
  if(EXISTS ${dir}/${f})
    message(FATAL_ERROR "${f} was written although --json was bad")
  endif()
endforeach()
expect(2 "--log" execute ${task} --skill hfvc --param 1 --params ${params} --json ${dir}/e.json
       --log ${dir}/link.json)
expect(2 "--markdown: the same path as --json" bench-solvers ${SRC}/problems/qp/small_lp.yaml
       --json ${dir}/same.md --markdown ${dir}/same.md)
expect(2 "--export-qp: exists and is a symbolic link" hfvc ${SRC}/problems/hfvc/box_top_slide.yaml
       --export-qp ${dir}/link.json)
expect(2 "--png: .* not a directory" perceive ${task} --png ${dir}/target.json/sub)
# A read-only directory (root may write anyway, and then the command runs).
file(MAKE_DIRECTORY ${dir}/ro)
execute_process(COMMAND chmod 555 ${dir}/ro)
execute_process(COMMAND ${EXE} solvers --quiet --json ${dir}/ro/x.json RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
if(rc EQUAL 2)
  if(NOT err MATCHES "cannot create files in directory '.*/ro': Permission denied")
    message(FATAL_ERROR "read-only directory: dishonest message: ${err}")
  endif()
elseif(NOT (rc EQUAL 0 AND EXISTS ${dir}/ro/x.json))
  message(FATAL_ERROR "read-only directory: exit ${rc}: ${err}")
endif()
execute_process(COMMAND chmod 755 ${dir}/ro)
# Every command that writes files declares them: a bad output is exit 2 naming the option before
# any input is read (the inputs below do not even exist, and the error is still the output's),
# and nothing is created.
set(nothing ${dir}/does_not_exist)
set(not_a_dir ${dir}/target.json/sub)  # below a regular file
expect(2 "--png: .* not a directory" params ${nothing}.yaml --png ${not_a_dir})
expect(2 "--out: .* not a directory" gen-data --out ${not_a_dir} --scenes 1)
expect(2 "--progress-file: exists and is a symbolic link" gen-data --out ${dir}/gd3 --scenes 1
       --progress-file ${dir}/link.json)
expect(2 "--png: .* not a directory" data-stats ${nothing} --png ${not_a_dir})
expect(2 "--png: .* not a directory" reach ${nothing}.yaml --png ${not_a_dir})
expect(2 "--out: exists and is a symbolic link" train --data ${nothing} --out ${dir}/link.json)
expect(2 "--loss-png: exists and is a symbolic link" train --data ${nothing} --out ${dir}/m.spm
       --loss-png ${dir}/link.json)
file(CREATE_LINK ${dir}/target.json ${dir}/lossy_loss.png SYMBOLIC)  # the default loss curve
expect(2 "--loss-png: exists and is a symbolic link" train --data ${nothing} --out ${dir}/lossy.spm)
expect(2 "--png: .* not a directory" eval-model --data ${nothing} --png ${not_a_dir})
# ensemble: a missing or non-model member names the file and writes nothing; one model is none.
set(shipped ${SRC}/models/hfvc_precondition.spm)
expect(2 "no_such.spm.*no such model file" ensemble ${shipped} ${dir}/no_such.spm --out ${dir}/e.spm)
expect(2 "task.yaml|demo.yaml.*bad magic" ensemble ${shipped} ${task} --out ${dir}/e.spm)
expect(2 "" ensemble ${shipped} --out ${dir}/e.spm)
expect(2 "--out: .* not a directory" ensemble ${shipped} ${shipped} --out ${not_a_dir})
if(EXISTS ${dir}/e.spm)
  message(FATAL_ERROR "a failed ensemble wrote its --out file")
endif()
expect(2 "--out: .* not a directory" suite --count 1 --out ${not_a_dir})
expect(2 "--markdown: exists and is a symbolic link" eval ${nothing} --markdown ${dir}/link.json)
expect(2 "--runs: .* not a directory" eval ${nothing} --runs ${not_a_dir})
expect(2 "--png: .* not a directory" eval ${nothing} --png ${not_a_dir})
file(WRITE ${dir}/eval-runs-no_suite "a file where eval's default --runs directory would go\n")
expect(2 "eval-runs-no_suite: --runs: .* not a directory" eval ${dir}/no_suite)
expect(2 "--png: .* not a directory" solve ${nothing}.yaml --png ${not_a_dir})
expect(2 "--log: .* not a directory" bench-labels --log ${not_a_dir})
expect(2 "--case" bench-labels --case no_such_case --log ${dir}/labels_log)
file(MAKE_DIRECTORY ${dir}/md)
file(CREATE_LINK ${dir}/target.json ${dir}/md/index.json SYMBOLIC)
expect(2 "index.json: dir: exists and is a symbolic link" merge-data ${dir}/md)
# Bad input with good outputs: exit 2 and the output directories are not created.
file(MAKE_DIRECTORY ${dir}/bad_suite)
file(WRITE ${dir}/bad_suite/task_000.yaml "name: [unclosed\n")
expect(2 "task_000.yaml" eval ${dir}/bad_suite --runs ${dir}/runs_out --png ${dir}/eval_png)
expect(2 "does_not_exist.yaml" solve ${nothing}.yaml --png ${dir}/solve_png)
expect(2 "does_not_exist.yaml" params ${nothing}.yaml --png ${dir}/params_png)
expect(2 "does_not_exist.yaml" reach ${nothing}.yaml --png ${dir}/reach_png)
expect(2 "--shard" gen-data --out ${dir}/gd4 --scenes 1 --shard 5/2)
expect(2 "--goal-steps-only: needs --goal-steps" gen-data --out ${dir}/gd5 --scenes 1 --goal-steps-only)
foreach(d runs_out eval_png solve_png params_png reach_png gd3 gd4 gd5 labels_log)
  if(EXISTS ${dir}/${d})
    message(FATAL_ERROR "${d} was created although the input was bad")
  endif()
endforeach()

# Good outputs still work, and leave no temporary or probe files behind.
expect(0 "" solvers --json ${dir}/good.json)
file(GLOB leftovers ${dir}/.shelfplan-probe-* ${dir}/.good.json.*)
if(leftovers)
  message(FATAL_ERROR "left behind: ${leftovers}")
endif()

# bench-perception: failed scenes are reported, and the run is exit 1 (noise 3 cm finds no
# planes); the errors are not printed as zeros.
execute_process(COMMAND ${EXE} bench-perception --count 2 --noise 0.03 --quiet
                --json ${dir}/bp.json RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "perception failed on 2 of 2 scenes")
  message(FATAL_ERROR "bench-perception --noise 0.03 exited ${rc}\n${out}\n${err}")
endif()
if(out MATCHES "position error \\(mm\\) +0\\.00")
  message(FATAL_ERROR "bench-perception printed zero errors for failed scenes:\n${out}")
endif()
file(READ ${dir}/bp.json bp)
if(NOT bp MATCHES "\"median_position_error_mm\": null")
  message(FATAL_ERROR "bench-perception JSON has errors for failed scenes:\n${bp}")
endif()
file(REMOVE_RECURSE ${dir})
