naowalk_module(kinematics
  SOURCES dh.cpp quaternion.cpp chain.cpp forward_kinematics.cpp jacobian.cpp dh_chain.cpp
          chain_reversal.cpp explicit_transforms.cpp nao_legs.cpp
  PUBLIC naowalk_common)
