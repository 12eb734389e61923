naowalk_module_test(sim
  SOURCES urdf_model_test.cpp urdf_kinematics_test.cpp mesh_loader_test.cpp bullet_world_test.cpp
          multibody_constraints_test.cpp joint_servo_test.cpp fsr_model_test.cpp
          ground_truth_test.cpp standing_pose_test.cpp nao_sim_test.cpp
  DEPS naowalk_sim naowalk_kinematics)
