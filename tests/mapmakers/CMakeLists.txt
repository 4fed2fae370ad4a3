# Every tests/mapmakers/*_test.cpp joins one executable; each TEST is labelled mapmakers.
file(GLOB mapmakers_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
orienteer_add_gtest(mapmakers_tests LABEL mapmakers SOURCES ${mapmakers_tests}
  LIBS orienteer::mapmakers fcl GTest::gtest_main orienteer_counting_allocator)
