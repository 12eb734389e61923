naowalk_module_test(ik
  SOURCES ik_method_test.cpp small_ldlt_test.cpp solve_test.cpp
          chain_ik_problem_test.cpp foot_to_foot_ik_test.cpp leg_ik_test.cpp
  DEPS naowalk_ik naowalk_lipm naowalk_allocation_counter)
