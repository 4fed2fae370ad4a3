# Google Benchmark programs: each tests/bench/<area>_*_bench.cpp becomes build/bin/<name>.
# Not part of ctest (speed is measured here, never asserted in unit tests). Run all with
#   cmake --build build --target bench     (prints each table)
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_custom_target(bench)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE ORIENTEER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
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
