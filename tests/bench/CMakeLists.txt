# Benchmarks: plain executables, not registered with ctest. Each block is self-contained.

# Stability measurement (issue 5): Measure for 8 sensors, ns per call.
if(TARGET naowalk_stability)
  add_executable(stability_bench stability_bench.cpp)
  target_compile_options(stability_bench PRIVATE ${NAOWALK_WARNINGS})
  target_link_libraries(stability_bench PRIVATE naowalk_stability)
endif()
