# Reports (report.html with rendered pictures), shared by the CLI and, later, the workbench.
add_library(plushreport STATIC Report.cxx)
target_include_directories(plushreport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(plushreport PUBLIC plushviews plushfilters PRIVATE nlohmann_json::nlohmann_json)
