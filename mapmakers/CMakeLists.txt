# Scene model, ground-truth interference, every mapmaker and map files, one folder a concern:
# src/scene (shapes, loader, convex pieces, poses), src/truth (FCL ground truth, validation),
# src/precise (thesis ch. 6-8), src/omnimodel (ch. 5), src/io (map files). Uses the kernel only;
# knows nothing of Qt or VTK.
# qhull (reentrant C library) computes 3-D convex hulls of body pieces (convex_pieces.cpp).
find_package(Qhull REQUIRED)
# Assimp reads mesh files (src/scene/mesh_reader.cpp); CGAL (header-only, exact kernel over GMP
# and MPFR) decomposes them exactly (src/scene/mesh_solid_3d.cpp, mesh_footprint_2d.cpp).
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)
file(GLOB_RECURSE ORIENTEER_MAPMAKERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The CGAL translation units build apart, so that CGAL's flags (-frounding-math) and its compile
# time stay with them; no other source includes CGAL.
set(ORIENTEER_CGAL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/scene/mesh_solid_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/scene/mesh_footprint_2d.cpp)
list(REMOVE_ITEM ORIENTEER_MAPMAKERS_SOURCES ${ORIENTEER_CGAL_SOURCES})
# OMPL's planners (src/motion/ompl_plan.cpp) or, without OMPL, their refusal (no_ompl.cpp).
if(ORIENTEER_HAVE_OMPL)
  list(REMOVE_ITEM ORIENTEER_MAPMAKERS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/motion/no_ompl.cpp)
else()
  list(REMOVE_ITEM ORIENTEER_MAPMAKERS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/motion/ompl_plan.cpp)
endif()
add_library(orienteer_mesh_cgal OBJECT ${ORIENTEER_CGAL_SOURCES})
target_include_directories(orienteer_mesh_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orienteer_mesh_cgal PRIVATE CGAL::CGAL Eigen3::Eigen orienteer_warnings)
# GCC 12 misreads CGAL's self-intersection traversal as using an uninitialised value.
target_compile_options(orienteer_mesh_cgal PRIVATE -Wno-maybe-uninitialized)
# CGAL's arrangement iterators downcast a face base to the face type they were built for, which
# UBSan's vptr check reports from CGAL's own headers; every other check stays on here.
if(ORIENTEER_SANITIZE)
  target_compile_options(orienteer_mesh_cgal PRIVATE -fno-sanitize=vptr)
endif()
set_target_properties(orienteer_mesh_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(orienteer_mapmakers STATIC ${ORIENTEER_MAPMAKERS_SOURCES}
  $<TARGET_OBJECTS:orienteer_mesh_cgal>)
add_library(orienteer::mapmakers ALIAS orienteer_mapmakers)
target_include_directories(orienteer_mapmakers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orienteer_mapmakers
  PUBLIC orienteer::kernel nlohmann_json::nlohmann_json
  PRIVATE fcl Qhull::qhull_r TBB::tbb assimp::assimp gmp mpfr urdfdom::urdfdom_model
          console_bridge::console_bridge orienteer_warnings)
if(ORIENTEER_HAVE_OMPL)
  # OMPL's headers as system headers: its warnings are not ours.
  target_include_directories(orienteer_mapmakers SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # libompl itself: the rest of OMPL_LIBRARIES (Boost's development libraries) it links on its own.
  list(GET OMPL_LIBRARIES 0 orienteer_ompl_library)
  target_link_libraries(orienteer_mapmakers PRIVATE ${orienteer_ompl_library})
  target_compile_definitions(orienteer_mapmakers PUBLIC ORIENTEER_HAVE_OMPL=1)
endif()
