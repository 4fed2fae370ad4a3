# The programs. The `cspace` command line is a small library of its own (one source file a
# sub-command, src/cli_<name>.cpp) so that tests could drive it in-process; main()s stay thin.
file(GLOB ORIENTEER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(orienteer_cli STATIC ${ORIENTEER_CLI_SOURCES})
add_library(orienteer::cli ALIAS orienteer_cli)
target_include_directories(orienteer_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orienteer_cli PUBLIC orienteer::mapmakers PRIVATE orienteer_warnings)

add_executable(cspace cspace_main.cpp)
# The counting allocator: map files record each build's own peak memory (memory_meter.hpp).
target_link_libraries(cspace PRIVATE orienteer::cli orienteer_counting_allocator orienteer_warnings)

if(ORIENTEER_BUILD_UI)
  add_executable(orienteer orienteer_main.cpp)
  orienteer_put_osmesa_first(orienteer)
  target_link_libraries(orienteer PRIVATE orienteer_counting_allocator orienteer_warnings)
endif()
