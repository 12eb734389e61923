# Benchmarks: plain executables bench_<module>, not registered with ctest (timings are
# machine-dependent); tools/bench builds and runs them. Each block is one benchmark.

# LIPM trajectory: ns per WalkPlan::Sample.
add_executable(bench_lipm lipm_bench.cpp)
target_compile_options(bench_lipm PRIVATE ${NAOWALK_WARNINGS})
target_link_libraries(bench_lipm PRIVATE naowalk_lipm naowalk_allocation_counter)

# Stability measurement: Measure for 8 sensors, ns per call.
add_executable(bench_stability stability_bench.cpp)
target_compile_options(bench_stability PRIVATE ${NAOWALK_WARNINGS})
target_link_libraries(bench_stability PRIVATE naowalk_stability)

# Rendering: frames per second of a humanoid scene and of the NAO URDF walk frame,
# ffmpeg encode time, WalkVideo recording the default walk's length.
add_executable(bench_render render_bench.cpp)
target_compile_options(bench_render PRIVATE ${NAOWALK_WARNINGS})
target_include_directories(bench_render PRIVATE ${CMAKE_SOURCE_DIR}/tests/render)
target_link_libraries(bench_render PRIVATE naowalk_render)
target_compile_definitions(bench_render PRIVATE NAOWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Kinematics and IK: FK, Jacobian, warm LM along a walk-like trajectory, and the
# Orocos KDL peer (ChainIkSolverPos_LMA, ChainIkSolverPos_NR_JL); built only where KDL is found.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  add_executable(bench_ik ik_bench.cpp)
  target_compile_options(bench_ik PRIVATE ${NAOWALK_WARNINGS})
  target_include_directories(bench_ik SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(bench_ik PRIVATE naowalk_ik naowalk_lipm ${orocos_kdl_LIBRARIES})
endif()

# Simulation: physics step of the standing NAO, against pybullet and MuJoCo
# (tests/bench/sim_bench_pybullet.py and sim_bench_mujoco.py in build/venv, where tools/bench
# installs both).
add_executable(bench_sim sim_bench.cpp)
target_compile_options(bench_sim PRIVATE ${NAOWALK_WARNINGS})
target_compile_definitions(bench_sim PRIVATE NAOWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                            NAOWALK_BUILD_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(bench_sim PRIVATE naowalk_sim)

# Controller (paper Figures 20-21): µs per 50 Hz cycle and per part without physics,
# LM and NR, with and without measurement; then the real `naowalk walk --quiet` for comparison.
add_executable(bench_control control_bench.cpp)
target_compile_options(bench_control PRIVATE ${NAOWALK_WARNINGS})
target_compile_definitions(bench_control PRIVATE NAOWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                NAOWALK_BUILD_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(bench_control PRIVATE naowalk_control)
add_dependencies(bench_control naowalk)
