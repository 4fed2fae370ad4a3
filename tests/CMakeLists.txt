find_package(GTest REQUIRED)
include(GoogleTest)

# orienteer_add_gtest(NAME LABEL <label> [OSMESA_FIRST] SOURCES ... LIBS ... [ENV VAR=value ...])
# One executable per component; each TEST is its own ctest entry carrying the label
# (kernel, mapmakers, cli or ui) that the CI and later checks select by. OSMESA_FIRST: the
# executable renders through VTK + OSMesa, so OSMesa must lead its link line (docs/architecture.md).
function(orienteer_add_gtest name)
  cmake_parse_arguments(ARG "OSMESA_FIRST" "LABEL" "SOURCES;LIBS;ENV" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(ARG_OSMESA_FIRST)
    orienteer_put_osmesa_first(${name})
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock orienteer_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    ORIENTEER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ORIENTEER_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    # util/sample_budget.hpp: sampling tests draw a tenth of their samples under the sanitizers
    ORIENTEER_TEST_SANITIZED=$<BOOL:${ORIENTEER_SANITIZE}>)
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${ARG_LABEL}
               ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ORIENTEER_SOURCE_DIR=${CMAKE_SOURCE_DIR};${ARG_ENV}")
endfunction()

foreach(area kernel mapmakers cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
if(ORIENTEER_BUILD_UI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
if(ORIENTEER_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(ORIENTEER_FUZZ)
  add_subdirectory(fuzz)
endif()
