find_package(benchmark REQUIRED)
add_executable(plush_bench bench_fields.cpp bench_segmenter.cpp bench_templates.cpp bench_mass_spring.cpp bench_flatten.cpp
  bench_removal.cpp bench_nesting.cpp bench_simulate.cpp bench_pattern.cpp bench_inputs.cpp)
target_link_libraries(plush_bench PRIVATE plushshapes plushfilters benchmark::benchmark)
target_compile_definitions(plush_bench PRIVATE PLUSH_SAMPLES_DIR="${PLUSH_SAMPLES_DIR}")
