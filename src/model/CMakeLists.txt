# The robot description without physics: the URDF read through urdfdom and checked, its forward
# kinematics, triangle meshes through assimp, the standing pose. sim and render build on it.
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
naowalk_module(model
  SOURCES urdf_model.cpp urdf_kinematics.cpp mesh_loader.cpp standing_pose.cpp
  PUBLIC naowalk_common
  PRIVATE ${urdfdom_LIBRARIES} assimp::assimp)
target_include_directories(naowalk_model SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
