# engine: task problems, skills, planner, drivers; cli/ is the `shelfplan` executable.
shelfplan_add_library(shelfplan_engine
  PUBLIC_DEPS shelfplan_sim shelfplan_precondition nlohmann_json::nlohmann_json
  EXCLUDE "/engine/cli/")
file(GLOB_RECURSE cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(shelfplan ${cli_srcs})
target_link_libraries(shelfplan PRIVATE shelfplan_engine CLI11::CLI11 shelfplan_flags)
target_compile_definitions(shelfplan PRIVATE SHELFPLAN_VERSION="${PROJECT_VERSION}")
set_target_properties(shelfplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
