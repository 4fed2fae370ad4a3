# Scene model, ground-truth interference, every mapmaker and map files, one folder a concern:
# src/scene (shapes, loader, convex pieces, poses), src/truth (FCL ground truth, validation),
# src/precise (thesis ch. 6-8), src/omnimodel (ch. 5), src/io (map files). Uses the kernel only;
# knows nothing of Qt or VTK.
# qhull (reentrant C library) computes 3-D convex hulls of body pieces (convex_pieces.cpp).
find_package(Qhull REQUIRED)
file(GLOB_RECURSE ORIENTEER_MAPMAKERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(orienteer_mapmakers STATIC ${ORIENTEER_MAPMAKERS_SOURCES})
add_library(orienteer::mapmakers ALIAS orienteer_mapmakers)
target_include_directories(orienteer_mapmakers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orienteer_mapmakers
  PUBLIC orienteer::kernel nlohmann_json::nlohmann_json
  PRIVATE fcl Qhull::qhull_r TBB::tbb urdfdom::urdfdom_model console_bridge::console_bridge
          orienteer_warnings)
