find_package(benchmark REQUIRED)
add_executable(law_bench law_bench.cpp)
target_link_libraries(law_bench PRIVATE demcrete_lib benchmark::benchmark)
