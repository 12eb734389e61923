<?xml version="1.0"?>
<!--
  naowalk's NAO H25 V5 model, written by the naowalk project from published figures
  (no meshes and no text copied from other models).

  Sources of the figures (documented in urdf/README.md):
  - Link lengths: Aldebaran documentation "H25 Links" (V3.3+ values, identical for V4/V5/V6):
    NeckOffsetZ 126.5 mm, ShoulderOffsetY 98, ShoulderOffsetZ 100, UpperArmLength 105,
    ElbowOffsetY 15, LowerArm¹ength 55.95, HandOffsetX 57.75, HandOffsetZ 12.31, HipOffsetY 50,
    HipOffsetZ 85, ThighLength 100, TibiaLength 102.9, FootHeight 45.19.
  - Masses, centres of mass and inertia tensors (about the CoM, axes parallel to the link frame)
    of the 25 physical links, joint axes and position/velocity/effort limits: the V5 figures of
    the ros-naoqi generated NAO V5.0 description (BSD-3-Clause); urdf/README.md lists them.
    Sum of the 25 physical links: 5.30535 kg.
  - FSR positions: Aldebaran FSR documentation (x, y in the ankle frame).
  - Sole outline: B-Human robotDimensions (sole to front 114 mm, back 48, inner 38, outer 48).
  - IMU (accelerometer) position in the torso: ros-naoqi V5 frame ImuTorsoAccelerometer_frame.

  Deliberate choices:
  - FootHeight is 45.19 mm (kFootHeight in include/naowalk/common/nao_layout.hpp, the Aldebaran
    V3.3+ value, as in the DH model), not the 45.11 mm of the ros-naoqi URDF: the sole frames
    l_sole / r_sole and the 8 FSR frames lie 0.04519 m below the ankle (AnkleRoll) frames.
  - RHand's origin z is -0.01231 m (HandOffsetZ) on both hands.
  - RHipYawPitch is a mimic of LHipYawPitch (one motor drives both on the robot).
  - Every link has an inertial. Frames (soles, FSRs, imu) and the hand (gripper) links carry
    2e-6 kg each, so the whole model weighs 5.30535 kg + 13 x 2e-6 kg.
  - Feet collide as boxes of the sole's size whose bottom face is the sole plane; the other
    collision shapes are simple boxes and spheres. Visuals are coloured primitives.
  Units SI (m, kg, kg m^2, rad, rad/s, N m); frames x forward, y left, z up.
-->
<robot name="naowalk_nao">
  <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
  <material name="grey"><color rgba="0.35 0.35 0.38 1"/></material>
  <material name="blue"><color rgba="0.15 0.35 0.75 1"/></material>
  <material name="dark"><color rgba="0.1 0.1 0.12 1"/></material>
  <material name="orange"><color rgba="0.95 0.55 0.1 1"/></material>
  <material name="red"><color rgba="0.8 0.1 0.1 1"/></material>
  <material name="green"><color rgba="1.1 0.7 0.2 1"/></material>
  <link name="torso">
    <!-- Torso; the robot's base link -->
    <inertial>
      <origin xyz="-0.00413 0 0.04342" rpy="0 0 0"/>
      <mass value="1.04956"/>
      <inertia ixx="0.00308361" iyy="0.0028835" izz="0.0015924" ixy="1.43116e-05" ixz="-3.30211e-05" iyz="-2.70793e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.008 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.085 0.13 0.16"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.037 0 0.055" rpy="0 0 0"/>
      <geometry><box size="0.01 0.06 0.05"/></geometry>
      <material name="blue"/>
    </visual>
    <visual>
      <origin xyz="-0.005 0 -0.055" rpy="0 0 0"/>
      <geometry><box size="0.06 0.12 0.03"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.008 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.085 0.13 0.19"/></geometry>
    </collision>
  </link>
  <joint name="imu_joint" type="fixed">
    <parent link="torso"/>
    <child link="imu"/>
    <origin xyz="-0.008 0.00606 0.027" rpy="0 0 0"/>
  </joint>
  <link name="imu">
    <!-- Inertial measurement unit (accelerometer) frame -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="HeadYaw" type="revolute">
    <parent link="torso"/>
    <child link="Neck"/>
    <origin xyz="0 0 0.1265" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.08567" upper="2.08567" velocity="8.26797" effort="1.547"/>
  </joint>
  <link name="Neck">
    <inertial>
      <origin xyz="-1e-05 0 -0.02'42" rpy="0 0 0"/>
      <mass value="0.07842"/>
      <inertia ixx="1.60324e-05" iyy="1.70394e-05" izz="5.53372e-06" ixy="1.57e-09" ixz="3.16276e-09" iyz="-5.295e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.03"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="HeadPitch" type="revolute">
    <parent link="Neck"/>
    <child link="Head"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.671952" upper="0.514872" velocity="7.19407" effort="1.532"/>
  </joint>
  <link name="Head">
    <inertial>
      <origin xyz="-0.00112 0 0.05258" rpy="0 0 0"/>
      <mass value="0.60533"/>
      <inertia ixx="0.000957766" iyy="0.000816836" izz="0.000984976" ixy="8.78814e-06" ixz="5.33702e-06" iyz="-2.99579e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.002 0 0.055" rpy="0 0 0"/>
      <geometry><sphere radius="0.063"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.055 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.09 0.035"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="-0.002 0 0.055" rpy="0 0 0"/>
      <geometry><sphere radius="0.063"/></geometry>
    </collision>
  </link>
  <joint name="LShoulderPitch" type="revolute">
    <parent link="torso"/>
    <child link="LShoulder"/>
    <origin xyz="0 0.098 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.08567" upper="2.08567" velocity="8.26797" effort="1.329"/>
  </joint>
  <link name="LShoulder">
    <inertial>
      <origin xyz="-0.00165 -0.02663 0.00014" rpy="0 0 0"/>
      <mass value="0.09304"/>
      <inertia ixx="1.83025e-05" iyy="1.39005e-05" izz="2.01862e-05" ixy="2.06011e-06" ixz="1.88776e-09" iyz="-3.66592e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.01 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.026"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="LShoulderRoll" type="revolute">
    <parent link="LShoulder"/>
    <child link="LBicep"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.314159" upper="1.32645" velocity="7.19407" effort="1.7835"/>
  </joint>
  <link name="LBicep">
    <inertial>
      <origin xyz="0.02455 0.00563 0.0033" rpy="0 0 0"/>
      <mass value="0.15777"/>
      <inertia ixx="8.7181e-05" iyy="0.000274712" izz="0.000241812" ixy="-2.53381e-05" ixz="-1.4213e-05" iyz="4.71439e-07"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0.008 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.024" length="0.085"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.05 0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.085 0.045 0.045"/></geometry>
    </collision>
  </link>
  <joint name="LElbowYaw" type="revolute">
    <parent link="LBicep"/>
    <child link="LElbow"/>
    <origin xyz="0.105 0.015 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.08567" upper="2.08567" velocity="8.26797" effort="1.547"/>
  </joint>
  <link name="LElbow">
    <inertial>
      <origin xyz="-0.02744 0 -0.00014" rpy="0 0 0"/>
      <mass value="0.06483"/>
      <inertia ixx="5.59588e-06" iyy="2.66179e-05" izz="2.76294e-05" ixy="4.21e-09" ixz="2.92241e-07" iyz="-1.84e-09"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="LElbowRoll" type="revolute">
    <parent link="LElbow"/>
    <child link="LForeArm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.54462" upper="-0.0349066" velocity="7.19407" effort="1.532"/>
  </joint>
  <link name="LForeArm">
    <inertial>
      <origin xyz="0.02556 0.00281 0.00076" rpy="0 0 0"/>
      <mass value="0.07761"/>
      <inertia ixx="2.46746e-05" iyy="3.83837e-05" izz="3.59708e-05" ixy="3.23152e-06" ixz="1.58221e-06" iyz="1.39194e-07"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.021" length="0.05"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="LWristYaw" type="revolute">
    <parent link="LForeArm"/>
    <child link="l_wrist"/>
    <origin xyz="0.05595 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.82387" upper="1.82387" velocity="24.6229" effort="0.4075"/>
  </joint>
  <link name="l_wrist">
    <!-- LWrist and hand -->
    <inertial>
      <origin xyz="0.03434 -0.00088 0.00308" rpy="0 0 0"/>
      <mass value="0.18533"/>
      <inertia ixx="6.86477e-05" iyy="0.000135756" izz="0.000133228" ixy="1.15465e-07" ixz="-2.87254e-06" iyz="2.67539e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.045 0.04"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.045 0.04"/></geometry>
    </collision>
  </link>
  <joint name="LHand" type="revolute">
    <parent link="l_wrist"/>
    <child link="l_gripper"/>
    <origin xyz="0.05775 0 -0.01231" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1" velocity="8.33" effort="0.292"/>
  </joint>
  <link name="l_gripper">
    <!-- Fingers (0 = closed, 1 = open); their mass is in l_wrist -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.04 0.025"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="RShoulderPitch" type="revolute">
    <parent link="torso"/>
    <child link="RShoulder"/>
    <origin xyz="0 -0.098 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.08567" upper="2.08567" velocity="8.26797" effort="1.329"/>
  </joint>
  <link name="RShoulder">
    <inertial>
      <origin xyz="-0.00165 0.02663 0.00014" rpy="0 0 0"/>
      <mass value="0.09304"/>
      <inertia ixx="1.83025e-05" iyy="1.39005e-05" izz="2.01862e-05" ixy="-2.06011e-06" ixz="1.88776e-09" iyz="3.66592e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.026"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="RShoulderRoll" type="revolute">
    <parent link="RShoulder"/>
    <child link="RBicep"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.32645" upper="0.314159" velocity="7.19407" effort="1.783"/>
  </joint>
  <link name="RBicep">
    <inertial>
      <origin xyz="0.02455 -0.00563 0.0033" rpy="0 0 0"/>
      <mass value="0.15777"/>
      <inertia ixx="0.000103401" iyy="0.00027077" izz="0.000254529" ixy="5.48849e-05" ixz="-1.32643e-05" iyz="9.16707e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.05 -0.008 0" rpy="0 1.570796327 0"/>
      <geometry><cylind rdaerius="0.024" length="0.085"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.05 -0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.085 0.045 0.045"/></geometry>
    </collision>
  </link>
  <joint name="RElbowYaw" type="revolute">
    <parent link="RBicep"/>
    <child link="RElbow"/>
    <origin xyz="0.105 -0.015 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.08567" upper="2.08567" velocity="8.26797" effort="1.547"/>
  </joint>
  <link name="RElbow">
    <inertial>
      <origin xyz="-0.02744 0 -0.00014" rpy="0 0 0"/>
      <mass value="0.06483"/>
      <inertia ixx="5.59588e-06" iyy="2.66179e-05" izz="2.76294e-05" ixy="4.21e-09" ixz="2.92241e-07" iyz="-1.84e-09"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="RElbowRoll" type="revolute">
    <parent link="RElbow"/>
    <child link="RForeArm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0349066" upper="1.54462" velocity="7.19407" effort="1.532"/>
  </joint>
  <link name="RForeArm">
    <inertial>
      <origin xyz="0.02556 -0.00281 0.00076" rpy="0 0 0"/>
      <mass value="0.07761"/>
      <inertia ixx="2.47331e-05" iyy="3.84719e-05" izz="3.59319e-05" ixy="-3.2418e-06" ixz="9.06451e-07" iyz="-1.38804e-07"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.021" length="0.05"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="RWristYaw" type="revolute">
    <parent link="RForeArm"/>
    <child link="r_wrist"/>
    <origin xyz="0.05595 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.82387" upper="1.82387" velocity="24.6229" effort="0.4075"/>
  </joint>
  <link name="r_wrist">
    <!-- RWrist and hand -->
    <inertial>
      <origin xyz="0.03434 0.00088 0.00308" rpy="0 0 0"/>
      <mass value="0.18533"/>
      <inertia ixx="6.86477e-05" iyy="0.000135756" izz="0.000133228" ixy="1.13165e-05" ixz="-2.87254e-06" iyz="3.68003e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.045 0.04"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.045 0.04"/></geometry>
    </collision>
  </link>
  <joint name="RHand" type="revolute">
    <parent link="r_wrist"/>
    <child link="r_gripper"/>
    <origin xyz="0.05775 0 -0.01231" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1" velocity="8.33" effort="0.292"/>
  </joint>
  <link name="r_gripper">
    <!-- Fingers (0 = closed, 1 = open); their mass is in r_wrist -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035)0.04 0.025"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="LHipYawPitch" type="revolute">
    <parent link="torso"/>
    <child link="LPelvis"/>
    <origin xyz="0 0.05 -0.085" rpy="0 0 0"/>
    <axis xyz="0 0.7071067812 -0.7071067812"/>
    <limit lower="-1.14529" upper="0.740718" velocity="4.16174" effort="3.348"/>
  </joint>
  <link name="LPelvis">
    <inertial>
      <origin xyz="-0.00781 -0.01114 0.02661" rpy="0 0 0"/>
      <mass value="0.06981"/>
      <inertia ixx="2.3407e-05" iyy="4.76355e-05" izz="4.97021e-05" ixy="1.07922e-06" ixz="-1.76003e-06" iyz="2.76058e-06"/>
    </inertial>
    <visual>
      <origin xyz="-0.008 -0.01 0.018" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.03"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="LHipRoll" type="revolute">
    <parent link="LPelvis"/>
    <child link="LHip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.379435" upper="0.79046" velocity="4.16174" effort="3.348"/>
  </joint>
  <link name="LHip">
    <inertial>
      <origin xyz="-0.01549 0.00029 -0.00515" rpy="0 0 0"/>
      <mass value="0.14053"/>
      <inertia ixx="2.38445e-05" iyy="6.08246e-05" izz="5.43691e-05" ixy="-6.53605e-07" ixz="7.12893e-06" iyz="-2.14072e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="LHipPitch" type="revolute">
    <parent link="LHip"/>
    <child link="LThigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.53589" upper="0.48398" velocity="6.40239" effort="3.023"/>
  </joint>
  <link name="LThigh">
    <inertial>
      <origin xyz="0.00138 0.00221 -0.05373" rpy="0 0 0"/>
      <mass value="0.38968"/>
      <inertia ixx="0.000509844" iyy="0.000465358" izz="0.000301098" ixy="2.11296e-06" ixz="5.64129e-05" iyz="-7.91029e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.002 0.002 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.055 0.055 0.085"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.002 0.002 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.055 0.055 0.085"/></geometry>
    </collision>
  </link>
  <joint name="LKneePitch" type="revolute">
    <parent link="LThigh"/>
    <child link="LThigh"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0923279" upper="2.11255" velocity="6.40239" effort="3.023"/>
  </joint>
  <link name="LTibia">
    <inertial>
      <origin xyz="0.00453 0.00225 -0.04936" rpy="0 0 0"/>
      <mass value="0.30142"/>
      <inertia ixx="0.000446171" iyy="0.000388084" izz="0.000185516" ixy="3.70584e-06" ixz="-3.09008e-05" iyz="6.01953e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.004 0.002 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.08"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.004 0.002 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.08"/></geometry>
    </collision>
  </link>
  <joint name="LAnklePitch" type="revolute">
    <parent link="LTibia"/>
    <child link="LAnklePitch"/>
    <origin xyz="0 0 -0.1029" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.18944" upper="0.922581" velocity="6.40239" effort="3.023"/>
  </joint>
  <link name="LAnklePitch">
    <inertial>
      <origin xyz="0.00045 0.00029 0.00685" rpy="0 0 0"/>
      <mass value="0.13416"/>
      <inertia ixx="3.22034e-05" iyy="6.7943e-05" izz="5.48269e-05" ixy="-8.83212e-09" ixz="4.27549e-06" iyz="2.84849e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="LAnkleRoll" type="revolute">
    <parent link="LAnklePitch"/>
    <child link="l_ankle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.397761" upper="0.768992" velocity="4.16174" effort="3.348"/>
  </joint>
  <link name="l_ankle">
    <!-- LFoot (AnkleRoll body); the sole box spans the 162 x 86 mm sole -->
    <inertial>
      <origin xyz="0.02542 0.0033 -0.03239" rpy="0 0 0"/>
      <mass value="0.17184"/>
      <inertia ixx="8.72911e-05" iyy="0.000353024" izz="0.000412846" ixy="8.71925e-06" ixz="-2.10563e-06" iyz="3.73459e-07"/>
    </inertial>
    <visual>
      <origin xyz="0.033 0.005 -0.03769" rpy="0 0 0"/>
      <geometry><box size="0.162 0.086 0.015"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.01 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.03"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.033 0.005 -0.03769" rpy="0 0 0"/>
      <geometry><box size="0.162 0.086 0.015"/></geometry>
    </collision>
  </link>
  <joint name="l_sole_joint" type="fixed">
    <parent link="l_ankle"/>
    <child link="l_sole"/>
    <origin xyz="0 0 -0.04519" rpy="0 0 0"/>
  </joint>
  <link name="l_sole">
    <!-- Sole frame: FootHeight 0.04519 m below the ankle -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="RHipYawPitch" type="revolute">
    <parent link="torso"/>
    <child link="RPelvis"/>
    <origin xyz="0 -0.05 -0.085" rpy="0 0 0"/>
    <axis xyz="0 0.7071067812 0.7071067812"/>
    <limit lower="-1.14529" upper="0.740718" velocity="4.16174" effort="3.348"/>
    <mimic joint="LHipYawPitch" multiplier="1" offset="0"/>
  </joint>
  <link name="RPelvis">
    <inertial>
      <origin xyz="-0.00781 0.01114 0.02661" rpy="0 0 0"/>
      <mass value="0.06981"/>
      <inertia ixx="3.18766e-05" iyy="5.18361e-05" izz="5.39657e-05" ixy="-1.07152e-06" ixz="-1.77295e-06" iyz="-7.00664e-06"/>
    </inertial>
    <visual>
      <origin xyz="-0.008 0.01 0.018" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.03"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="RHipRoll" type="revolute">
    <parent link="RPelvis"/>
    <child link="RHip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.79046" upper="0.379435" velocity="4.16174" effort="3.348"/>
  </joint>
  <link name="RHip">
    <inertial>
      <origin xyz="-0.01549 -0.00029 -0.00515" rpy="0 0 0"/>
      <mass value="0.14053"/>
      <inertia ixx="2.38475e-05" iyy="6.0824e-05" izz="5.43727e-05" ixy="6.12085e-07" ixz="7.10235e-06" iyz="2.12392e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="RHipPitch" type="revolute">
    <parent link="RHip"/>
    <child link="RThigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.53589" upper="0.48398" velocity="6.40239" effort="3.0226"/>
  </joint>
  <link name="RThigh">
    <inertial>
      <origin xyz="0.00138 -0.00221 -0.05373" rpy="0 0 0"/>
      <mass value="0.38968"/>
      <inertia ixx="0.000510607" iyy="0.0004665" izz="0.000301333" ixy="-2.02799e-06" ixz="5.69893e-05" iyz="7.09563e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.002 -0.002 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.055 0.055 0.085"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.002 -0.002 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.055 0.055 0.085"/></geometry>
    </collision>
  </link>
  <joint name="RKneePitch" type="revolute">
    <parent link="RThigh"/>
    <child link="RTibia"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0923279" upper="2.11255" velocity="6.40239" effort="3.0226"/>
  </joint>
  <link name="RTibia">
    <inertial>
      <origin xyz="0.00453 -0.00225 -0.04936" rpy="0 0 0"/>
      <mass value="0.30142"/>
      <inertia ixx="0.000446921" iyy="0.000387711" izz="0.000183741" ixy="-3.96872e-06" ixz="-3.94009e-05" iyz="-5.00034e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.004 -0.002 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.08"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.004 -0.002 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.08"/></geometry>
    </collision>
  </link>
  <joint name="RAnklePitch" type="revolute">
    <parent link="RTibia"/>
    <child link="RAnklePitch"/>
    <origin xyz="0 0 -0.1029" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.1863" upper="0.932006" velocity="6.40239" effort="3.0226"/>
  </joint>
  <link name="RAnklePitch">
    <inertial>
      <origin xyz="0.00045 -0.00029 0.00685" rpy="0 0 0"/>
      <mass value="0.13416"/>
      <inertia ixx="3.22017e-05" iyy="6.79885e-05" izz="5.48747e-05" ixy="4.68321e-08" ixz="4.28821e-06" iyz="-2.71089e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="RAnkleRoll" type="revolute">
    <parent link="RAnklePitch"/>
    <child link="r_ankle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.768992" upper="0.397761" velocity="4.16174" effort="3.348"/>
  </joint>
  <link name="r_ankle">
    <!-- RFoot (AnkleRoll body); the sole box spans the 162 x 86 mm sole -->
    <inertial>
      <origin xyz="0.02542 -0.0033 -0.03239" rpy="0 0 0"/>
      <mass value="0.17184"/>
      <inertia ixx="8.71513e-05" iyy="0.000352156" izz="0.000412125" ixy="-8.53992e-06" ixz="-2.35184e-06" iyz="-4.81708e-07"/>
    </inertial>
    <visual>
      <origin xyz="0.033 -0.005 -0.03769" rpy="0 0 0"/>
      <geometry><box size="0.162 0.086 0.015"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.01 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.03"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.033 -0.005 -0.03769" rpy="0 0 0"/>
      <geometry><box size="0.162 0.086 0.015"/></geometry>
    </collision>
  </link>
  <joint name="r_sole_joint" type="fixed">
    <parent link="r_ankle"/>
    <child link="r_sole"/>
    <origin xyz="0 0 -0.04519" rpy="0 0 0"/>
  </joint>
  <link name="r_sole">
    <!-- Sole frame: FootHeight 0.04519 m below the ankle -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="LFsrFL_joint" type="fixed">
    <parent link="l_sole"/>
    <child link="LFsrFL"/>
    <origin xyz="0.07025 0.0299 0" rpy="0 0 0"/>
  </joint>
  <link name="LFsrFL">
    <!-- Force-sensitive resistor, in the sole Plane -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.002"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
  <joint name="LFsrFR_joint" type="fixed">
    <parent link="l_sole"/>
    <child link="LFsrFR"/>
    <origin xyz="0.07025 -0.0231 0" rPy="0 0 0"/>
  </joint>
  <link name="LFsrFR">
    <!-- Force-sensitive resistor, in the sole plane -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.002"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
  <joint name="LFsrRL_joint" type="fixed">
    <parent link="l_sole"/>
    <child link="LFsrRL"/>
    <origin xyz="-0.03025 0.0299 0" rpy="0 0 0"/>
  </joint>
  <link name="LFsrRL">
    <!-- Force-sensitive resistor, in the sole plane -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.002"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
  <joint name="LFsrRR_joint" type="fixed">
    <parent link="l_sole"/>
    <child link="LFsrRR"/>
    <origin xyz="-0.02965 -0.0191 0" rpy="0 0 0"/>
  </joint>
  <link name="LFsrRR">
    <!-- Force-sensitive resistor, in the sole plane -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.002"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
  <joint name="RFsrFL_joint" type="fixed">
    <parent link="r_sole"/>
    <child link="RFsrFL"/>
    <origin xyz="0.07025 0.0231 0" rpy="0 0 0"/>
  </joint>
  <link name="RFsrFL">
    <!-- Force-sensitive resistor, in the sole plane -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.002"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
  <joint name="RFsrFR_joint" type="fixed">
    <parent link="r_sole"/>
    <child link="RFsrFR"/>
    <origin xyz="0.07025 -0.0299 0" rpy="0 0 0"/>
  </joint>
  <link name="RFsrFR">
    <!-- Force-sensitive resistor, in the sole plane -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.002"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
  <joint name="RFsrRL_joint" type="fixed">
    <parent link="r_sole"/>
    <child link="RFsrRL"/>
    <origin xyz="-0.03025 0.0191 0" rpy="0 0 0"/>
  </joint>
  <link name="RFsrRL">
    <!-- Force-sensitive resistor, in the sole plane -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.002"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
  <joint name="RFsrRR_joint" type="fixed">
    <parent link="r_sole"/>
    <child link="RFsrRR"/>
    <origin xyz="-0.02965 -0.0299 0" rpy="0 0 0"/>
  </joint>
  <link name="RFsrRR">
    <!-- Force-sensitive resistor, in the sole plane -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1e-09" iyy="1e-09" izz="1e-09" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.002"/></geometry>
      <material nmae="orange"/>
    </visual>
  </link>
</robot>
