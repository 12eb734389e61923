naowalk_module(lipm
  SOURCES walk_params.cpp torso_motion.cpp foot_motion.cpp walk_plan.cpp plan_csv.cpp
  PUBLIC naowalk_common)
