cmake_minimum_required(VERSION 3.25)
project(Orienteer VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Global configuration-space maps of rigid bodies")

# Layers (see README "Architecture"): app -> orienteer-ui -> mapmakers -> kernel.
option(ORIENTEER_BUILD_UI "Build the Qt/VTK application and its library" ON)
option(ORIENTEER_BUILD_TESTS "Build the test suite" ON)
option(ORIENTEER_BUILD_BENCH "Build the Google Benchmark programs in tests/bench" ON)
option(ORIENTEER_FUZZ "Build the libFuzzer harnesses in tests/fuzz (needs clang)" OFF)
option(ORIENTEER_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ORIENTEER_MPI "Build cspace to run across MPI ranks (docs/cluster.md) when MPI is found" ON)
option(ORIENTEER_OMPL "Build cspace plan's OMPL planners (docs/cspace.md) when OMPL is found" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# Every executable and shared library lands in build/bin (docs/cspace.md: build/bin/cspace).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_library(orienteer_warnings INTERFACE)
target_compile_options(orienteer_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(ORIENTEER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fcl REQUIRED)
find_package(TBB REQUIRED)
# urdfdom reads URDF robot descriptions (mapmakers/src/scene/urdf_reader.cpp); console_bridge is
# its logger, whose messages the reader turns into errors.
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
# Open MPI (Debian libopenmpi-dev): `mpirun -np N cspace map ...` (docs/cluster.md). Optional:
# without it cspace is the one-process program it always is outside mpirun.
set(ORIENTEER_HAVE_MPI OFF)
if(ORIENTEER_MPI)
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(ORIENTEER_HAVE_MPI ON)
  endif()
endif()
message(STATUS "Orienteer: MPI ${ORIENTEER_HAVE_MPI}")
# OMPL (Debian libompl-dev): `cspace plan --planner rrtconnect|kpiece|…` (docs/cspace.md).
# Optional: without it `cspace plan` has its own cell planner only.
set(ORIENTEER_HAVE_OMPL OFF)
if(ORIENTEER_OMPL)
  find_package(ompl QUIET)
  if(OMPL_FOUND)
    set(ORIENTEER_HAVE_OMPL ON)
  endif()
endif()
message(STATUS "Orienteer: OMPL ${ORIENTEER_HAVE_OMPL}")

add_subdirectory(kernel)
add_subdirectory(mapmakers)
if(ORIENTEER_BUILD_UI)
  add_subdirectory(orienteer-ui)
endif()
add_subdirectory(app)

if(ORIENTEER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
