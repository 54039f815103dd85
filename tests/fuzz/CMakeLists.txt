# libFuzzer targets. A fuzz build compiles only the readers under test (not CGAL, Bullet, ...):
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DSHELFPLAN_FUZZ=ON
#   cmake --build build-fuzz -j2
#   build-fuzz/fuzz/task_loader_fuzz -max_total_time=60 tests/fuzz/corpus/task
set(core_srcs
  ${PROJECT_SOURCE_DIR}/geometry/input_error.cpp ${PROJECT_SOURCE_DIR}/geometry/yaml_fields.cpp
  ${PROJECT_SOURCE_DIR}/geometry/input_file.cpp
  ${PROJECT_SOURCE_DIR}/geometry/pose.cpp ${PROJECT_SOURCE_DIR}/geometry/primitive.cpp
  ${PROJECT_SOURCE_DIR}/geometry/shelf.cpp ${PROJECT_SOURCE_DIR}/geometry/catalogue.cpp
  ${PROJECT_SOURCE_DIR}/geometry/scene.cpp ${PROJECT_SOURCE_DIR}/geometry/scene_yaml.cpp)

# shelfplan_add_fuzzer(NAME SOURCES...) : NAME.cpp in this folder plus the sources it reads with.
function(shelfplan_add_fuzzer name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp ${core_srcs} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE Eigen3::Eigen yaml-cpp)
  target_compile_options(${name} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

shelfplan_add_fuzzer(task_loader_fuzz ${PROJECT_SOURCE_DIR}/engine/task_problem.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/qps_reader_fuzz.cpp)
  file(GLOB optim_reader_srcs ${PROJECT_SOURCE_DIR}/optim/qps_reader.cpp
    ${PROJECT_SOURCE_DIR}/optim/quadratic_program.cpp)
  shelfplan_add_fuzzer(qps_reader_fuzz ${optim_reader_srcs})
endif()

# The HFVC problem reader, with solver names passed in (no backends linked).
shelfplan_add_fuzzer(hfvc_problem_fuzz ${PROJECT_SOURCE_DIR}/optim/hfvc/hfvc_problem.cpp
  ${PROJECT_SOURCE_DIR}/optim/hfvc/contacts.cpp ${PROJECT_SOURCE_DIR}/geometry/contact_grid.cpp
  ${PROJECT_SOURCE_DIR}/optim/solver.cpp
  ${PROJECT_SOURCE_DIR}/optim/quadratic_program.cpp)
# The YAML QP reader (the QPS reader has its own target above).
shelfplan_add_fuzzer(qp_yaml_fuzz ${PROJECT_SOURCE_DIR}/optim/qp_yaml.cpp
  ${PROJECT_SOURCE_DIR}/optim/quadratic_program.cpp)
