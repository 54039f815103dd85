# libFuzzer targets: one executable per *_fuzz.cpp. Configure a separate clang build:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DSHELFPLAN_FUZZ=ON -DSHELFPLAN_BUILD_BENCH=OFF
#   cmake --build build-fuzz --target task_loader_fuzz && build-fuzz/fuzz/task_loader_fuzz -max_total_time=60
file(GLOB fuzz_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src IN LISTS fuzz_srcs)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE shelfplan_engine)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
