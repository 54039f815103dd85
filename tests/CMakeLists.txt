# One GoogleTest executable per source folder; every *_test.cpp under tests/<folder>/ joins it.
shelfplan_add_test(geometry_tests geometry shelfplan_geometry)
shelfplan_add_test(optim_tests optim shelfplan_optim)
shelfplan_add_test(sim_tests sim shelfplan_sim)
shelfplan_add_test(precondition_tests precondition shelfplan_precondition HDF5::HDF5)
# The dataset tests look inside the files they write (what the format spends on bookkeeping).
target_include_directories(precondition_tests SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
shelfplan_add_test(engine_tests engine shelfplan_engine)

# End-to-end checks of the command line: exit codes and messages.
add_test(NAME cli.help COMMAND shelfplan --help)
add_test(NAME cli.bad_input_exit_code COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:shelfplan> -DSRC=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli_exit_codes.cmake)
add_test(NAME cli.bad_input COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:shelfplan> -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli_bad_input.cmake)
add_test(NAME cli.interrupt_bench_solvers COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli_interrupt.sh $<TARGET_FILE:shelfplan> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.execute_png COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:shelfplan> -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli_execute_png.cmake)
add_test(NAME cli.execute_topple COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:shelfplan> -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli_execute_topple.cmake)
add_test(NAME cli.params_execute_roundtrip COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:shelfplan> -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli_params.cmake)
add_test(NAME cli.eval_seed COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:shelfplan> -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli_eval_seed.cmake)
add_test(NAME cli.ensemble COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:shelfplan> -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli_ensemble.cmake)
add_test(NAME cli.calibrate COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:shelfplan> -DOUT=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli_calibrate.cmake)
add_test(NAME cli.gen_data COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:shelfplan> -DOUT=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli_gen_data.cmake)
add_test(NAME cli.train_current_labels COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:shelfplan> -DOUT=${CMAKE_CURRENT_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli_train_current_labels.cmake)

if(SHELFPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
