# Render setups shared by the workbench, reports and plushlab-render.
add_library(plushviews STATIC FieldView.cxx SeamsView.cxx PatternView.cxx ViewImage.cxx MetricsPlot.cxx)
target_include_directories(plushviews PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(plushviews PRIVATE plushcore PUBLIC
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::RenderingFreeType
  VTK::InteractionStyle VTK::IOXML VTK::IOLegacy VTK::IOImage VTK::RenderingLabel
  VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingContextOpenGL2)

add_executable(plushlab-render render_main.cpp)
target_link_libraries(plushlab-render PRIVATE plushviews CLI11::CLI11)
target_compile_definitions(plushlab-render PRIVATE PLUSH_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS plushlab-render MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
# Object factories (OpenGL render window, fonts) register in the TUs that
# include their modules' headers: the library's own, since ViewImage makes windows.
vtk_module_autoinit(TARGETS plushviews MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle
  VTK::RenderingContextOpenGL2)
