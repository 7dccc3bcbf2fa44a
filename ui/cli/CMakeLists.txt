add_executable(plushlab main.cpp CliCommon.cpp ParameterOptions.cpp PatternCommands.cpp ModelCommands.cpp
  Stuffing.cpp TrainSegmenter.cpp)
target_compile_definitions(plushlab PRIVATE PLUSH_VERSION="${PROJECT_VERSION}")
target_link_libraries(plushlab PRIVATE plushfilters plushreport CLI11::CLI11 nlohmann_json::nlohmann_json)
