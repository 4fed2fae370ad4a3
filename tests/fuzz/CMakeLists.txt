# libFuzzer harnesses (clang only): configure with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DORIENTEER_FUZZ=ON -DORIENTEER_BUILD_UI=OFF
# The loader sources are compiled into the harness itself so that they carry the fuzzer's
# coverage instrumentation and the sanitizers.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ORIENTEER_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
endif()
find_package(Qhull REQUIRED)
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)
# Every scene source (the loader reaches meshes, their repair and URDF), periodic.cpp (DOF
# ranges) and cspace_map.cpp, which the scene sources' set and trace helpers name; the kernel
# library itself is linked uninstrumented.
file(GLOB scene_src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/mapmakers/src/scene/*.cpp)
list(APPEND scene_src ${CMAKE_SOURCE_DIR}/mapmakers/src/periodic.cpp
  ${CMAKE_SOURCE_DIR}/mapmakers/src/cspace_map.cpp)
function(orienteer_fuzz_harness name)
  add_executable(${name} ${name}.cpp ${scene_src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/mapmakers/include
    ${CMAKE_SOURCE_DIR}/kernel/include)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json
    Qhull::qhull_r assimp::assimp CGAL::CGAL gmp mpfr urdfdom::urdfdom_model orienteer::kernel)
endfunction()

# Scene JSON: the loader end to end.
orienteer_fuzz_harness(scene_loader_fuzz)
# Mesh files: the reader, the repair and the exact decompositions.
orienteer_fuzz_harness(mesh_fuzz)
# URDF files: urdfdom and our reading of its links, joints and collision geometry.
orienteer_fuzz_harness(urdf_fuzz)
