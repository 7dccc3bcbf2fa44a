add_executable(plushlab main.cpp)
target_link_libraries(plushlab PRIVATE plushfilters CLI11::CLI11)
