<?xml version="1.0"?>
<!-- Trisk (thesis §4.1): a 6-DOF arm (yaw, shoulder pitch, elbow pitch, and a spherical wrist:
     roll, pitch, roll) with a 3-finger hand (one flex joint per finger, one spread joint that
     turns fingers 1 and 2 about the approach axis), and a pan/tilt neck carrying the camera.
     Frames: x forward towards the table, y to the robot's left, z up; the table top is z = 0
     and the torso stands at the origin. At zero joint angles the arm points straight forward.
     Used by the kinematics (hal/kinematics) and the physics scene (sim/). -->
<robot name="trisk">
  <!-- Each link's <visual> is its <collision> box, in the paint the simulator's camera renders
       the robot in (sim/scene_faces.cpp), for rviz and robot_state_publisher. -->
  <material name="dark paint"><color rgba="0.275 0.243 0.235 1"/></material>
  <link name="torso">
    <inertial><mass value="20"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="-0.05 0 0.15"/><geometry><box size="0.16 0.2 0.3"/></geometry><material name="dark paint"/></visual>
    <collision><origin xyz="-0.05 0 0.15"/><geometry><box size="0.16 0.2 0.3"/></geometry></collision>
  </link>

  <joint name="shoulder_yaw" type="revolute">
    <parent link="torso"/><child link="shoulder"/>
    <origin xyz="0 0 0.30"/><axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="1.5"/>
  </joint>
  <link name="shoulder">
    <inertial><mass value="2.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder"/><child link="upper_arm"/>
    <origin xyz="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="60" velocity="1.5"/>
  </joint>
  <link name="upper_arm">
    <inertial><origin xyz="0.225 0 0"/><mass value="2.5"/>
      <inertia ixx="0.003" iyy="0.045" izz="0.045" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.225 0 0"/><geometry><box size="0.45 0.08 0.08"/></geometry><material name="dark paint"/></visual>
    <collision><origin xyz="0.225 0 0"/><geometry><box size="0.45 0.08 0.08"/></geometry></collision>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="0.45 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="40" velocity="1.5"/>
  </joint>
  <link name="forearm">
    <inertial><origin xyz="0.2 0 0"/><mass value="1.5"/>
      <inertia ixx="0.002" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.2 0 0"/><geometry><box size="0.40 0.06 0.06"/></geometry><material name="dark paint"/></visual>
    <collision><origin xyz="0.2 0 0"/><geometry><box size="0.40 0.06 0.06"/></geometry></collision>
  </link>

  <joint name="wrist_roll" type="continuous">
    <parent link="forearm"/><child link="wrist_a"/>
    <origin xyz="0.40 0 0"/><axis xyz="1 0 0"/>
    <limit effort="10" velocity="2.0"/>
  </joint>
  <link name="wrist_a">
    <inertial><mass value="0.3"/><inertia ixx="0.0003" iyy="0.0003" izz="0.0003" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist_a"/><child link="wrist_b"/>
    <origin xyz="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="10" velocity="2.0"/>
  </joint>
  <link name="wrist_b">
    <inertial><mass value="0.3"/><inertia ixx="0.0003" iyy="0.0003" izz="0.0003" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <joint name="tool_roll" type="continuous">
    <parent link="wrist_b"/><child link="palm"/>
    <origin xyz="0 0 0"/><axis xyz="1 0 0"/>
    <limit effort="10" velocity="2.0"/>
  </joint>
  <link name="palm">
    <inertial><origin xyz="0.06 0 0"/><mass value="0.6"/>
      <inertia ixx="0.0006" iyy="0.0006" izz="0.0006" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.06 0 0"/><geometry><box size="0.08 0.09 0.09"/></geometry><material name="dark paint"/></visual>
    <collision><origin xyz="0.06 0 0"/><geometry><box size="0.08 0.09 0.09"/></geometry></collision>
  </link>

  <!-- The grasp point between the fingertips: the arm's tool frame. Its z axis is the
       approach direction (the palm's x), its x axis the palm's -z (towards finger 3). -->
  <joint name="tool_frame" type="fixed">
    <parent link="palm"/><child link="tool"/>
    <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="tool"/>

  <!-- Fingers 1 and 2 turn about the approach axis with the spread; finger 3 opposes them. The
       fingers are 7 cm long, 2 cm wide and 1.2 cm thick, their knuckles 3.5 cm off the approach
       axis: opened to -0.3 rad they span 11 cm (objects up to 8 cm across); opened just enough
       for a Token Test token, the hand fits between its neighbours 2 cm away. -->
  <joint name="spread_1" type="revolute">
    <parent link="palm"/><child link="finger_1_base"/>
    <origin xyz="0.10 0.013 0.035"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="2" velocity="1.0"/>
  </joint>
  <link name="finger_1_base">
    <inertial><mass value="0.05"/><inertia ixx="5e-5" iyy="5e-5" izz="5e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="finger_1" type="revolute">
    <parent link="finger_1_base"/><child link="finger_1_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="1.6" effort="3" velocity="1.5"/>
  </joint>
  <link name="finger_1_link">
    <inertial><origin xyz="0.035 0 0"/><mass value="0.08"/>
      <inertia ixx="5e-5" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.035 0 0"/><geometry><box size="0.07 0.02 0.012"/></geometry><material name="dark paint"/></visual>
    <collision><origin xyz="0.035 0 0"/><geometry><box size="0.07 0.02 0.012"/></geometry></collision>
  </link>

  <joint name="spread_2" type="revolute">
    <parent link="palm"/><child link="finger_2_base"/>
    <origin xyz="0.10 -0.013 0.035"/><axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="2" velocity="1.0"/>
    <mimic joint="spread_1" multiplier="1" offset="0"/>
  </joint>
  <link name="finger_2_base">
    <inertial><mass value="0.05"/><inertia ixx="5e-5" iyy="5e-5" izz="5e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="finger_2" type="revolute">
    <parent link="finger_2_base"/><child link="finger_2_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="1.6" effort="3" velocity="1.5"/>
  </joint>
  <link name="finger_2_link">
    <inertial><origin xyz="0.035 0 0"/><mass value="0.08"/>
      <inertia ixx="5e-5" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.035 0 0"/><geometry><box size="0.07 0.02 0.012"/></geometry><material name="dark paint"/></visual>
    <collision><origin xyz="0.035 0 0"/><geometry><box size="0.07 0.02 0.012"/></geometry></collision>
  </link>

  <joint name="finger_3" type="revolute">
    <parent link="palm"/><child link="finger_3_link"/>
    <origin xyz="0.10 0 -0.035"/><axis xyz="0 -1 0"/>
    <limit lower="-0.3" upper="1.6" effort="3" velocity="1.5"/>
  </joint>
  <link name="finger_3_link">
    <inertial><origin xyz="0.035 0 0"/><mass value="0.08"/>
      <inertia ixx="5e-5" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.035 0 0"/><geometry><box size="0.07 0.02 0.012"/></geometry><material name="dark paint"/></visual>
    <collision><origin xyz="0.035 0 0"/><geometry><box size="0.07 0.02 0.012"/></geometry></collision>
  </link>

  <!-- The neck: pan and tilt, with the camera looking along its x axis. -->
  <joint name="neck_pan" type="revolute">
    <parent link="torso"/><child link="neck"/>
    <origin xyz="-0.10 0 0.75"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="1.0"/>
  </joint>
  <link name="neck">
    <inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="neck_tilt" type="revolute">
    <parent link="neck"/><child link="head"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1.4" effort="5" velocity="1.0"/>
  </joint>
  <link name="head">
    <inertial><mass value="1.0"/><inertia ixx="0.002" iyy="0.002" izz="0.002" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="camera_mount" type="fixed">
    <parent link="head"/><child link="camera"/>
    <origin xyz="0.06 0 0.04"/>
  </joint>
  <link name="camera"/>
</robot>
