# The Qt workbench (plushlab-workbench). A library, so the QTest tests drive the same window.
find_package(Qt5 REQUIRED COMPONENTS Widgets Concurrent)
set(CMAKE_AUTOMOC ON)
add_library(plushworkbench STATIC Workbench.cxx ParameterPanel.cxx PipelineRunner.cxx SeamEditCommand.cxx
            MeshChangeCommand.cxx ParameterChangeCommand.cxx PartEditDialog.cxx StuffedToyDock.cxx
            WorkbenchSettings.cxx RunProgress.cxx AboutText.cxx)
target_include_directories(plushworkbench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(plushworkbench PUBLIC plushviews plushreport plushfilters Qt5::Widgets Qt5::Concurrent VTK::GUISupportQt
                      PRIVATE nlohmann_json::nlohmann_json)
set_source_files_properties(AboutText.cxx PROPERTIES COMPILE_DEFINITIONS PLUSH_VERSION="${PROJECT_VERSION}")

add_executable(plushlab-workbench main.cpp)
target_link_libraries(plushlab-workbench PRIVATE plushworkbench)
target_compile_definitions(plushlab-workbench PRIVATE PLUSH_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS plushlab-workbench MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
