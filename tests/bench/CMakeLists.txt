# Benchmarks: plain executables, not registered with ctest (timings are machine-dependent).
if(TARGET naowalk_lipm)
  add_executable(bench_lipm lipm_bench.cpp)
  target_compile_options(bench_lipm PRIVATE ${NAOWALK_WARNINGS})
  target_link_libraries(bench_lipm PRIVATE naowalk_lipm)
endif()
