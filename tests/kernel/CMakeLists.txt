# Every tests/kernel/*_test.cpp joins one executable; each TEST is a ctest entry labelled kernel.
file(GLOB kernel_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
orienteer_add_gtest(kernel_tests LABEL kernel SOURCES ${kernel_tests}
  LIBS orienteer::kernel GTest::gtest_main orienteer_counting_allocator)
