# The programs. The `cspace` command line is a small library of its own (one source file a
# sub-command, src/cli_<name>.cpp) so that tests could drive it in-process; main()s stay thin.
file(GLOB ORIENTEER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# Across MPI ranks (docs/cluster.md): src/cluster/mpi_*.cpp with Open MPI, else no_mpi.cpp. MPI
# stays here: mapmakers only cuts a projection into subtrees (omnimodel/partition.hpp).
if(ORIENTEER_HAVE_MPI)
  file(GLOB ORIENTEER_CLUSTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cluster/mpi_*.cpp)
else()
  set(ORIENTEER_CLUSTER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/cluster/no_mpi.cpp)
endif()
add_library(orienteer_cli STATIC ${ORIENTEER_CLI_SOURCES} ${ORIENTEER_CLUSTER_SOURCES})
add_library(orienteer::cli ALIAS orienteer_cli)
target_include_directories(orienteer_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orienteer_cli PUBLIC orienteer::mapmakers PRIVATE orienteer_warnings)
if(ORIENTEER_HAVE_MPI)
  target_link_libraries(orienteer_cli PRIVATE MPI::MPI_C)
  # The C API only: no deprecated C++ bindings from mpi.h.
  target_compile_definitions(orienteer_cli PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  target_compile_definitions(orienteer_cli PUBLIC ORIENTEER_HAVE_MPI=1)
endif()

add_executable(cspace cspace_main.cpp)
# The counting allocator: map files record each build's own peak memory (memory_meter.hpp).
target_link_libraries(cspace PRIVATE orienteer::cli orienteer_counting_allocator orienteer_warnings)

if(ORIENTEER_BUILD_UI)
  add_executable(orienteer orienteer_main.cpp)
  orienteer_put_osmesa_first(orienteer)
  target_link_libraries(orienteer PRIVATE orienteer_counting_allocator orienteer_warnings)
endif()
