# Each CLI test runs build/bin/cspace (or orienteer) as a user would.
add_library(orienteer_test_process STATIC ${CMAKE_SOURCE_DIR}/tests/util/run_process.cpp)
target_include_directories(orienteer_test_process PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(orienteer_test_process PUBLIC
  ORIENTEER_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER cli_tests EXCLUDE REGEX "/mpi_[^/]*_test\\.cpp$")
orienteer_add_gtest(cli_tests LABEL cli SOURCES ${cli_tests}
  LIBS orienteer_test_process GTest::gtest_main)
add_dependencies(cli_tests cspace)
if(ORIENTEER_HAVE_OMPL)
  target_compile_definitions(cli_tests PRIVATE ORIENTEER_HAVE_OMPL=1) # `plan --planner rrtconnect`
endif()
if(TARGET orienteer)
  add_dependencies(cli_tests orienteer)
  target_compile_definitions(cli_tests PRIVATE ORIENTEER_HAVE_GUI=1)
endif()

# cspace under mpirun (docs/cluster.md), only in a build with MPI. CI runs as root on one 2-core
# machine without a hostfile: Open MPI must be allowed to run as root, stay on this host (shared
# memory and self only) and oversubscribe.
if(ORIENTEER_HAVE_MPI)
  file(GLOB mpi_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi_*_test.cpp)
  orienteer_add_gtest(mpi_tests LABEL cli SOURCES ${mpi_tests}
    LIBS orienteer_test_process orienteer::mapmakers GTest::gtest_main
    ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl=self,vader;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_rmaps_base_oversubscribe=1")
  target_compile_definitions(mpi_tests PRIVATE ORIENTEER_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(mpi_tests cspace)
endif()
