naowalk_module_test(kinematics
  SOURCES dh_test.cpp quaternion_test.cpp chain_test.cpp forward_kinematics_test.cpp
          jacobian_test.cpp dh_chain_test.cpp chain_reversal_test.cpp explicit_transforms_test.cpp
          nao_legs_test.cpp
  DEPS naowalk_kinematics)
