naowalk_module_test(control
  SOURCES controller_options_test.cpp pose_targets_test.cpp pose_tolerance_test.cpp plan_check_test.cpp
          sole_clearance_test.cpp
          walk_statistics_test.cpp walk_controller_test.cpp
  DEPS naowalk_control naowalk_sim)
