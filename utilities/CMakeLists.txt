# Utilities: post-processing tools and benchmarks, one folder each.
add_executable(benchmarkShear benchmarkShear/benchmarkShear.cpp)
target_link_libraries(benchmarkShear PRIVATE pendularIO Boost::program_options pendular_warnings)
