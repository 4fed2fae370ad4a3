# Qt6 widgets + off-screen VTK rendering (docs/architecture.md). Uses mapmakers + kernel.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Test)
# Debian's VTK has Qt5-only GUI support: list components explicitly and never ask for
# GUISupportQt / RenderingQt (a bare find_package(VTK) fails looking for Qt5).
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonTransforms
  FiltersCore FiltersGeneral FiltersSources FiltersModeling
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)

# The GLEW/GLX remedy (docs/architecture.md): Debian's VTK starts GL through a GLX build of
# GLEW. This tiny shared library interposes glXGetProcAddress[ARB] (answering with
# OSMesaGetProcAddress while an OSMesa context is current) and glewInit (turning the GLX-only
# error codes 3/4 into success). It must precede libGLX/libOpenGL in the executable's lookup
# order to interpose at all, hence orienteer_put_osmesa_first() below.
add_library(orienteer_glremedy SHARED src/glremedy/gl_remedy.c)
target_link_libraries(orienteer_glremedy PRIVATE PkgConfig::OSMESA ${CMAKE_DL_LIBS})
set_target_properties(orienteer_glremedy PROPERTIES C_VISIBILITY_PRESET default)

file(GLOB ORIENTEER_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/include/orienteer/ui/*.hpp)
add_library(orienteer_ui STATIC ${ORIENTEER_UI_SOURCES})
add_library(orienteer::ui ALIAS orienteer_ui)
set_target_properties(orienteer_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(orienteer_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orienteer_ui
  PUBLIC orienteer::mapmakers Qt6::Core Qt6::Gui Qt6::Widgets PkgConfig::OSMESA ${VTK_LIBRARIES}
  PRIVATE orienteer_warnings)
vtk_module_autoinit(TARGETS orienteer_ui MODULES ${VTK_LIBRARIES})
# SpaceMouse through libspnav (libspnav-dev, .ci/setup); without it the feature is off.
pkg_check_modules(SPNAV IMPORTED_TARGET GLOBAL spnav)
if(SPNAV_FOUND)
  target_link_libraries(orienteer_ui PRIVATE PkgConfig::SPNAV)
  target_compile_definitions(orienteer_ui PRIVATE ORIENTEER_HAVE_SPNAV=1)
endif()

# orienteer_put_osmesa_first(<executable>)
# Links the executable against the remedy and libOSMesa as its *first* libraries, before
# orienteer_ui and with it glvnd's libOpenGL/libGLX that Qt6::Gui and VTK drag in. The dynamic
# linker searches DT_NEEDED entries in link order, so otherwise plain GL calls bind to glvnd and
# the image is silently black. Call it before any other target_link_libraries() on the target.
# --no-as-needed keeps both although main() calls neither directly (tests check the order).
function(orienteer_put_osmesa_first target)
  get_target_property(existing ${target} LINK_LIBRARIES)
  if(existing)
    message(FATAL_ERROR "orienteer_put_osmesa_first(${target}) must come before other links")
  endif()
  target_link_options(${target} PRIVATE -Wl,--no-as-needed)
  target_link_libraries(${target} PRIVATE orienteer_glremedy PkgConfig::OSMESA orienteer_ui)
endfunction()
