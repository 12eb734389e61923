# Benchmarks: plain executables, not registered with ctest.

# ik_bench: kinematics / ik timings and the Orocos KDL peer; built only where KDL is installed.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  add_executable(ik_bench ik_bench.cpp)
  target_compile_options(ik_bench PRIVATE ${NAOWALK_WARNINGS})
  target_include_directories(ik_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(ik_bench PRIVATE naowalk_ik ${orocos_kdl_LIBRARIES})
endif()
