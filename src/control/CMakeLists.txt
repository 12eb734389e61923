naowalk_module(control
  SOURCES controller_options.cpp pose_targets.cpp pose_tolerance.cpp plan_check.cpp sole_clearance.cpp
          walk_controller.cpp walk_statistics.cpp cycle_record.cpp cycle_steps.cpp
          walk_command.cpp footstep_planner.cpp zmp_preview.cpp torso_estimator.cpp
          three_mass_model.cpp balance_options.cpp balance_controller.cpp
  PUBLIC naowalk_common naowalk_lipm naowalk_kinematics naowalk_ik naowalk_stability)
