# Benchmarks: plain executables bench_<module>, not registered with ctest (timings are
# machine-dependent). Each block is self-contained.

# LIPM trajectory (issue 2): ns per WalkPlan::Sample.
if(TARGET naowalk_lipm)
  add_executable(bench_lipm lipm_bench.cpp)
  target_compile_options(bench_lipm PRIVATE ${NAOWALK_WARNINGS})
  target_link_libraries(bench_lipm PRIVATE naowalk_lipm)
endif()

# Stability measurement (issue 5): Measure for 8 sensors, ns per call.
if(TARGET naowalk_stability)
  add_executable(bench_stability stability_bench.cpp)
  target_compile_options(bench_stability PRIVATE ${NAOWALK_WARNINGS})
  target_link_libraries(bench_stability PRIVATE naowalk_stability)
endif()
