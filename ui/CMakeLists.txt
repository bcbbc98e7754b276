# The desktop window (Qt6 Widgets + Qt Charts) and the VTK 3-D view, as one static library that
# the `divenav` executable links. Everything that touches Qt or VTK lives here; core/ stays free
# of both. Headers that app/ includes (main_window_entry.hpp, headless_render.hpp) are Qt-free.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Concurrent)
# Debian's VTK config references the target MPI::MPI_C, so MPI is looked for first (C is enabled
# in the top-level project() for this). Only the VTK modules used are asked for: never
# GUISupportQt / RenderingQt / ViewsQt, which Debian builds against Qt5.
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms CommonMath
  FiltersCore FiltersSources FiltersGeneral
  RenderingCore RenderingOpenGL2 RenderingUI RenderingFreeType RenderingAnnotation
  InteractionStyle)

# Xlib and GLX directly only to bring the GL driver up on a thread of its own at start-up
# (vtk/gl_warm_up.*); Qt's xcb platform and VTK use both already.
find_package(X11 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS GLX)

file(GLOB_RECURSE DIVENAV_UI_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(divenav_ui STATIC ${DIVENAV_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/divenav.qrc)
set_target_properties(divenav_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(divenav_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The window's QCoreApplication::applicationVersion, from project(VERSION) like `divenav --version`.
target_compile_definitions(divenav_ui PRIVATE DIVENAV_PROJECT_VERSION="${PROJECT_VERSION}")
target_link_libraries(divenav_ui
  PUBLIC divenav_core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts
         Qt6::Concurrent
  PRIVATE ${VTK_LIBRARIES} X11::X11 OpenGL::GLX)
# VTK headers are system headers for us: their warnings are not ours to fix.
get_target_property(_divenav_vtk_includes VTK::CommonCore INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(divenav_ui SYSTEM PRIVATE ${_divenav_vtk_includes})
vtk_module_autoinit(TARGETS divenav_ui MODULES ${VTK_LIBRARIES})
