# Google Benchmark programs: each tests/bench/<area>_*_bench.cpp becomes build/bin/<name>.
# Not part of ctest (speed is measured here, never asserted in unit tests). Run all with
#   cmake --build build --target bench     (prints each table)
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_custom_target(bench)

# bench/plot: the benches' --plot DIR charts (VTK charts off-screen through OSMesa, no Qt).
# VTK is found here, not in plot/, so the benches in this directory see its imported targets.
if(ORIENTEER_BUILD_UI)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel ChartsCore RenderingCore RenderingContext2D
    RenderingContextOpenGL2 RenderingOpenGL2 RenderingFreeType IOImage)
  add_library(orienteer_bench_plot STATIC plot/bench_plot.cpp)
  # OSMesa and the GLEW/GLX remedy lead every consumer's link line (docs/architecture.md
  # "Rendering"); --no-as-needed keeps the remedy, which no code calls by name.
  target_link_options(orienteer_bench_plot INTERFACE -Wl,--no-as-needed)
  target_link_libraries(orienteer_bench_plot
    PUBLIC orienteer_glremedy PkgConfig::OSMESA ${VTK_LIBRARIES} PRIVATE orienteer_warnings)
  vtk_module_autoinit(TARGETS orienteer_bench_plot MODULES ${VTK_LIBRARIES})
else()
  # Without VTK, --plot fails with a one-line error naming the CMake option.
  add_library(orienteer_bench_plot STATIC plot/bench_plot_unavailable.cpp)
endif()
target_include_directories(orienteer_bench_plot PUBLIC ${CMAKE_SOURCE_DIR}/tests)
set(plotting_benches mapmakers_omnimodel_bench mapmakers_multibody_bench mapmakers_precise_bench)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE ORIENTEER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(name IN_LIST plotting_benches)
    target_link_libraries(${name} PRIVATE orienteer_bench_plot) # first: OSMesa leads
  endif()
  if(name MATCHES "^ui_")
    if(NOT ORIENTEER_BUILD_UI)
      continue()
    endif()
    orienteer_put_osmesa_first(${name})
  elseif(name MATCHES "^kernel_")
    target_link_libraries(${name} PRIVATE orienteer::kernel)
  else()
    target_link_libraries(${name} PRIVATE orienteer::mapmakers)
  endif()
  if(name STREQUAL "mapmakers_precise_plan_bench")
    # Issue #14: FCL on the raw meshes (omplapp_fcl_check.hpp) and, with OMPL, OMPL.app's planners.
    target_link_libraries(${name} PRIVATE fcl)
    if(ORIENTEER_HAVE_OMPL)
      target_include_directories(${name} SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
      list(GET OMPL_LIBRARIES 0 orienteer_ompl_library)
      target_link_libraries(${name} PRIVATE ${orienteer_ompl_library})
    endif()
  endif()
  if(name STREQUAL "mapmakers_mesh_bench")
    # Issue #13: `cspace import` in-process, and FCL on the raw meshes as OMPL.app checks them.
    target_link_libraries(${name} PRIVATE orienteer::cli fcl)
  endif()
  # Peak memory columns come from the counting allocator (kernel/memory_meter.hpp).
  target_link_libraries(${name} PRIVATE benchmark::benchmark orienteer_counting_allocator
                        orienteer_warnings)
  add_custom_command(TARGET bench POST_BUILD COMMAND ${name} --benchmark_repetitions=5
    --benchmark_report_aggregates_only=true WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} VERBATIM)
  add_dependencies(bench ${name})
endforeach()

# The plotting library's own test renders charts and reads the PNGs back (label ui: it renders).
if(ORIENTEER_BUILD_UI)
  orienteer_add_gtest(bench_plot_tests LABEL ui SOURCES plot/bench_plot_test.cpp
    LIBS orienteer_bench_plot GTest::gtest_main)
endif()
