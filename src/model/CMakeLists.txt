# The robot description without physics: the URDF read through urdfdom and checked, its forward
# kinematics, triangle meshes through assimp, the standing pose. sim and render build on it.
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
pkg_check_modules(tinyxml2 REQUIRED IMPORTED_TARGET tinyxml2)  # the joints checked before urdfdom
naowalk_module(model
  SOURCES urdf_model.cpp urdf_kinematics.cpp mesh_loader.cpp standing_pose.cpp mass_split.cpp
  PUBLIC naowalk_common
  PRIVATE ${urdfdom_LIBRARIES} assimp::assimp PkgConfig::tinyxml2)
target_include_directories(naowalk_model SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
