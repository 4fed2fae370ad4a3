# libFuzzer harnesses (clang only): configure with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DORIENTEER_FUZZ=ON -DORIENTEER_BUILD_UI=OFF
# The loader sources are compiled into the harness itself so that they carry the fuzzer's
# coverage instrumentation and the sanitizers.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ORIENTEER_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
endif()
find_package(Qhull REQUIRED)
set(src ${CMAKE_SOURCE_DIR}/mapmakers/src/scene)
add_executable(scene_loader_fuzz scene_loader_fuzz.cpp
  ${src}/scene_loader.cpp ${src}/shape.cpp ${src}/scene.cpp ${src}/configuration.cpp
  ${src}/geometry_2d.cpp ${src}/convex_pieces.cpp ${src}/pose.cpp
  ${src}/mesh.cpp ${src}/mesh_reader.cpp ${src}/mesh_repair.cpp ${src}/mesh_solid_3d.cpp
  ${src}/mesh_footprint_2d.cpp)
target_include_directories(scene_loader_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/mapmakers/include
  ${CMAKE_SOURCE_DIR}/kernel/include)
target_compile_options(scene_loader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -g)
target_link_options(scene_loader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)
target_link_libraries(scene_loader_fuzz PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json Qhull::qhull_r
  assimp::assimp CGAL::CGAL)

# Mesh files: the reader, the repair and the exact decompositions.
add_executable(mesh_fuzz mesh_fuzz.cpp ${src}/mesh.cpp ${src}/mesh_reader.cpp
  ${src}/mesh_repair.cpp ${src}/mesh_solid_3d.cpp ${src}/mesh_footprint_2d.cpp)
target_include_directories(mesh_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/mapmakers/include)
target_compile_options(mesh_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -g)
target_link_options(mesh_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(mesh_fuzz PRIVATE Eigen3::Eigen assimp::assimp CGAL::CGAL)
