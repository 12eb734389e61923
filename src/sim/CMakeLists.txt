# Bullet in double precision: the Debian package's float64 configuration names its libraries
# *-float64 and needs BT_USE_DOUBLE_PRECISION in every file that includes Bullet.
find_package(Bullet REQUIRED CONFIGS BulletConfig-float64.cmake)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)

naowalk_module(sim
  SOURCES urdf_model.cpp urdf_kinematics.cpp mesh_loader.cpp bullet_world.cpp multibody_constraints.cpp
          multibody_mass_matrix.cpp robot_constraint_solver.cpp joint_servo.cpp
          fsr_model.cpp ground_truth.cpp standing_pose.cpp nao_sim.cpp
  DEPS naowalk_common Eigen3::Eigen)
target_include_directories(naowalk_sim SYSTEM PRIVATE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}
                           ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(naowalk_sim PRIVATE BT_USE_DOUBLE_PRECISION)
target_link_directories(naowalk_sim PUBLIC ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS})
target_link_libraries(naowalk_sim PRIVATE ${BULLET_LIBRARIES} ${urdfdom_LIBRARIES} assimp::assimp)
