# svLis-m: the n-D set-theoretic kernel (thesis ch. 3). Knows nothing of C-space, scenes or Qt.
file(GLOB ORIENTEER_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(orienteer_kernel STATIC ${ORIENTEER_KERNEL_SOURCES})
add_library(orienteer::kernel ALIAS orienteer_kernel)
target_include_directories(orienteer_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orienteer_kernel
  PUBLIC Eigen3::Eigen Boost::headers Threads::Threads
  PRIVATE orienteer_warnings)
