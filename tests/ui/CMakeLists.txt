# Every tests/ui/*_test.cpp joins one executable (OSMesa first on its link line); label ui.
# main() comes from ui_test_main.cpp: it forces Qt's offscreen platform and drops DISPLAY.
file(GLOB ui_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
orienteer_add_gtest(ui_tests LABEL ui OSMESA_FIRST
  SOURCES ${ui_tests} ${CMAKE_CURRENT_SOURCE_DIR}/ui_test_main.cpp
  LIBS Qt6::Test)
