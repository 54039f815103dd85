# shelfplan_precondition: the dataset schema (HDF5) and the learned precondition model (libtorch).
# torch and HDF5 are private: no public header of this folder includes them.
file(GLOB_RECURSE precondition_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT precondition_srcs)  # nothing landed yet
  add_library(shelfplan_precondition INTERFACE)
  target_link_libraries(shelfplan_precondition INTERFACE shelfplan_optim)
  return()
endif()
add_library(shelfplan_precondition STATIC ${precondition_srcs})
target_include_directories(shelfplan_precondition PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shelfplan_precondition PUBLIC shelfplan_flags shelfplan_optim
  PRIVATE HDF5::HDF5 ${TORCH_LIBRARIES})
target_include_directories(shelfplan_precondition SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
set_target_properties(shelfplan_precondition PROPERTIES POSITION_INDEPENDENT_CODE ON)
