naowalk_module(ik
  SOURCES ik_method.cpp foot_to_foot_ik.cpp leg_ik.cpp
  PUBLIC naowalk_common naowalk_kinematics)
