# Each CLI test runs build/bin/cspace (or orienteer) as a user would.
add_library(orienteer_test_process STATIC ${CMAKE_SOURCE_DIR}/tests/util/run_process.cpp)
target_include_directories(orienteer_test_process PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(orienteer_test_process PUBLIC
  ORIENTEER_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
orienteer_add_gtest(cli_tests LABEL cli SOURCES ${cli_tests}
  LIBS orienteer_test_process GTest::gtest_main)
add_dependencies(cli_tests cspace)
if(TARGET orienteer)
  add_dependencies(cli_tests orienteer)
  target_compile_definitions(cli_tests PRIVATE ORIENTEER_HAVE_GUI=1)
endif()
