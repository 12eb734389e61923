naowalk_module_test(model
  SOURCES urdf_model_test.cpp urdf_kinematics_test.cpp mesh_loader_test.cpp standing_pose_test.cpp
          mass_split_test.cpp
  DEPS naowalk_model naowalk_kinematics)
