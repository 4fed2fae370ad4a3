# svLis-m: the n-D set-theoretic kernel (thesis ch. 3). Knows nothing of C-space, scenes or Qt.
file(GLOB ORIENTEER_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(orienteer_kernel STATIC ${ORIENTEER_KERNEL_SOURCES})
add_library(orienteer::kernel ALIAS orienteer_kernel)
target_include_directories(orienteer_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orienteer_kernel
  PUBLIC Eigen3::Eigen Boost::headers Threads::Threads
  PRIVATE orienteer_warnings)

# The counting allocator (counting_allocator/): replaces the global operator new/delete to count
# live and peak heap bytes for kernel/memory_meter.hpp. An OBJECT library so that linking it puts
# the replacement into the program itself; link it into executables only (the programs, benches
# and the tests that check memory figures). Without it, the meter reports "unavailable".
add_library(orienteer_counting_allocator OBJECT counting_allocator/counting_allocator.cpp)
target_link_libraries(orienteer_counting_allocator PRIVATE orienteer_warnings)
