# Every tests/ui/*_test.cpp joins one executable (OSMesa first on its link line); label ui.
# main() comes from ui_test_main.cpp: it forces Qt's offscreen platform and drops DISPLAY.
# Qt's imported targets are directory-scoped: orienteer-ui's find_package does not reach here.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
file(GLOB ui_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
orienteer_add_gtest(ui_tests LABEL ui OSMESA_FIRST
  SOURCES ${ui_tests} ${CMAKE_CURRENT_SOURCE_DIR}/ui_test_main.cpp
  LIBS Qt6::Test orienteer_test_process)
add_dependencies(ui_tests orienteer cspace) # drive_mode_test runs `cspace drive` for its ground truth

# The same tiny renderer linked both ways round (docs/architecture.md: link order matters), for
# link_order_probe_test: glvnd first must give an explained RenderError, never a black picture.
add_executable(ui_probe_osmesa_first probe/link_order_probe.cpp)
orienteer_put_osmesa_first(ui_probe_osmesa_first)
find_library(ORIENTEER_GLVND_OPENGL OpenGL REQUIRED)
find_library(ORIENTEER_GLVND_GLX GLX REQUIRED)
add_executable(ui_probe_glvnd_first probe/link_order_probe.cpp)
target_link_options(ui_probe_glvnd_first PRIVATE -Wl,--no-as-needed)
target_link_libraries(ui_probe_glvnd_first PRIVATE
  ${ORIENTEER_GLVND_OPENGL} ${ORIENTEER_GLVND_GLX} orienteer_glremedy PkgConfig::OSMESA orienteer_ui)
add_dependencies(ui_tests ui_probe_osmesa_first ui_probe_glvnd_first)
