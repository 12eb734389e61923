# Benchmarks: executables only, not registered with ctest. Each block is self-contained.

# sim_bench: physics step of the standing NAO, against pybullet (tests/bench/sim_bench_pybullet.py).
if(TARGET naowalk_sim)
  add_executable(sim_bench sim_bench.cpp)
  target_compile_options(sim_bench PRIVATE ${NAOWALK_WARNINGS})
  target_compile_definitions(sim_bench PRIVATE NAOWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               NAOWALK_BUILD_DIR="${CMAKE_BINARY_DIR}")
  target_link_libraries(sim_bench PRIVATE naowalk_sim)
endif()
