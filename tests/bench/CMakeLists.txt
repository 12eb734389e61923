# Benchmarks: plain executables bench_<module>, not registered with ctest (timings are
# machine-dependent). Each block is self-contained.

# Simulation (issue 4): physics step of the standing NAO, against pybullet
# (tests/bench/sim_bench_pybullet.py in build/venv).
if(TARGET naowalk_sim)
  add_executable(bench_sim sim_bench.cpp)
  target_compile_options(bench_sim PRIVATE ${NAOWALK_WARNINGS})
  target_compile_definitions(bench_sim PRIVATE NAOWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                              NAOWALK_BUILD_DIR="${CMAKE_BINARY_DIR}")
  target_link_libraries(bench_sim PRIVATE naowalk_sim)
endif()
