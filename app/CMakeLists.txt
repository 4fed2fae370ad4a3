# Thin main()s: all behaviour lives in the libraries below.
add_executable(cspace cspace_main.cpp)
target_link_libraries(cspace PRIVATE orienteer::mapmakers orienteer_warnings)

if(ORIENTEER_BUILD_UI)
  add_executable(orienteer orienteer_main.cpp)
  orienteer_put_osmesa_first(orienteer)
  target_link_libraries(orienteer PRIVATE orienteer_warnings)
endif()
