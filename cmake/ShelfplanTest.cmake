include(GoogleTest)
# shelfplan_add_test(NAME DIR LIBS...) builds every *_test.cpp in tests/DIR into one GoogleTest
# executable and registers each test case with ctest through gtest_discover_tests.
function(shelfplan_add_test name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir})
endfunction()
