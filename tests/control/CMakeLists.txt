naowalk_module_test(control
  SOURCES controller_options_test.cpp pose_targets_test.cpp pose_tolerance_test.cpp plan_check_test.cpp
          sole_clearance_test.cpp
          walk_statistics_test.cpp walk_controller_test.cpp zmp_preview_test.cpp footstep_planner_test.cpp
          torso_estimator_test.cpp three_mass_model_test.cpp walk_command_test.cpp
          balance_options_test.cpp cycle_steps_test.cpp
  DEPS naowalk_control naowalk_sim)
