naowalk_module_test(lipm
  SOURCES walk_params_test.cpp torso_motion_test.cpp foot_motion_test.cpp walk_plan_test.cpp
          plan_csv_test.cpp
  DEPS naowalk_lipm naowalk_allocation_counter)
