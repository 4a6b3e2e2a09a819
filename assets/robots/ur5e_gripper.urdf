<?xml version="1.0"?>
<!--
  UR5e arm + 2F-85-class parallel gripper with GelSight-Mini-sized pads: the twin's own robot model,
  authored from the published parameters in shared/reference/ur5e-and-gripper.md (no published URDF
  or mesh was copied). Units: m, kg, kg m^2, rad, N, N m, s.

  Frame conventions (also in docs/robot.md):
  - base_link = the robot's mount on the table; the scenario places it in the world (by default the
    base frame IS the world frame). z up. It coincides with the base frame of UR's DH table (the
    "base" of the UR controller), so the arm at q = 0 stretches along -x.
  - Arm link frames follow the ROS-style joint origins of the reference sheet; every arm joint turns
    about its link's z axis. wrist_3_link equals DH frame 6: its origin is on the tool flange face,
    z out of the flange.
  - flange: fixed, identical to wrist_3_link; the wrist F/T sensor sits here (gripper_mount_joint
    joins the gripper to it, so the mount's reaction is the F/T wrench).
  - Tool frame (gripper_body, tcp): z = approach direction (out of the flange, toward the object);
    the fingers close along tool y; x = y cross z.
  - left_finger sits at +y, right_finger at -y (right_finger's frame is turned by pi about z so both
    fingers share one geometry). Finger joint value 0 = fully open (85 mm between pad faces),
    0.0425 = closed (pad faces meet at y = 0); positive = closing.
  - Each finger frame's y = 0 plane is its pad face; the pad link sits 2.25 mm behind the face.
  - tcp: fixed, on the tool z axis midway between the pad faces, at the centre of the pad height
    (0.14 m from the flange).
  Inertias: arm values are the published UR5e ones with their inertia-frame rotations; gripper parts
  are uniform boxes of the drawn size. Joint damping is a modest guess (the UR5e's is not published);
  the twin applies it as a torque, not through Bullet's link damping.
-->
<robot name="ur5e_gripper">

  <!-- ===================== arm ===================== -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.008325" ixy="0" ixz="0" iyy="0.008325" iyz="0" izz="0.01125"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/base_link.obj"/></geometry></visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.09"/></geometry>
    </collision>
  </link>

  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 -0.00193 -0.02561" rpy="1.5707963267948966 0 0"/>
      <mass value="3.761"/>
      <inertia ixx="0.00700210" ixy="7.3e-7" ixz="-1.053e-5" iyy="0.00648091" iyz="0.00049994" izz="0.00657286"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/shoulder_link.obj"/></geometry></visual>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.15"/></geometry>
    </collision>
  </link>

  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 0 0"/>
      <mass value="8.058"/>
      <inertia ixx="0.01505885" ixy="-5.4e-5" ixz="5.63e-6" iyy="0.33388086" iyz="-1.81e-6" izz="0.33247207"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/upper_arm_link.obj"/></geometry></visual>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.18"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2125 0 0.12" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.425"/></geometry>
    </collision>
  </link>

  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.2422 0 0.0265" rpy="0 0 0"/>
      <mass value="2.846"/>
      <inertia ixx="0.00399632" ixy="-1.365e-5" ixz="0.00137272" iyy="0.07879254" iyz="-6.6e-6" izz="0.07848510"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/forearm_link.obj"/></geometry></visual>
    <collision>
      <origin xyz="0 0 0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.17"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.1961 0 0.02" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.038" length="0.3922"/></geometry>
    </collision>
  </link>

  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 -0.01634 -0.0018" rpy="1.5707963267948966 0 0"/>
      <mass value="1.37"/>
      <inertia ixx="0.00165491" ixy="-2.82e-6" ixz="-4.38e-6" iyy="0.00135962" iyz="0.00010157" izz="0.00126279"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/wrist_1_link.obj"/></geometry></visual>
    <collision>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.13"/></geometry>
    </collision>
  </link>

  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0.01634 -0.0018" rpy="-1.5707963267948966 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.00135617" ixy="-2.74e-6" ixz="4.44e-6" iyy="0.00127827" iyz="-5.048e-5" izz="0.00096614"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/wrist_2_link.obj"/></geometry></visual>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.13"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.03 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </collision>
  </link>

  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 -0.001159" rpy="0 0 0"/>
      <mass value="0.365"/>
      <inertia ixx="0.00018694" ixy="6e-8" ixz="-1.7e-7" iyy="0.00018908" iyz="-9.2e-7" izz="0.00025756"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/wrist_3_link.obj"/></geometry></visual>
    <collision>
      <origin xyz="0 0 -0.0229" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0375" length="0.0458"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1625" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0.1333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
    <dynamics damping="0.3" friction="0"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 -0.0997 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
    <dynamics damping="0.3" friction="0"/>
  </joint>
  <!-- rpy (-pi/2, 0, 0) is the same rotation as the (pi/2, pi, pi) often quoted. -->
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0.0996 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
    <dynamics damping="0.3" friction="0"/>
  </joint>

  <!-- ===================== flange and gripper ===================== -->
  <link name="flange"/>
  <joint name="flange_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- 0.805 kg body (with the fingers and pads the gripper is 0.925 kg, the 2F-85's; reference
       ur5e-and-gripper.md), 75 x 130 x 100 mm, from the flange face along tool z; inertia of a
       uniform box. -->
  <link name="gripper_body">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.805"/>
      <inertia ixx="0.00180454" ixy="0" ixz="0" iyy="0.00104818" iyz="0" izz="0.00151103"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/gripper_body.obj"/></geometry></visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.075 0.13 0.10"/></geometry>
    </collision>
  </link>
  <joint name="gripper_mount_joint" type="fixed">
    <parent link="flange"/><child link="gripper_body"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="tcp"/>
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_body"/><child link="tcp"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
  </joint>

  <!-- Fingers: 50 g plates 22 x 8 x 70 mm behind the pads. Effort 235 N = the 2F-85's top grip force. -->
  <link name="left_finger">
    <inertial>
      <origin xyz="0 0.0085 0.025" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.06833e-5" ixy="0" ixz="0" iyy="2.24333e-5" iyz="0" izz="2.28333e-6"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/finger.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/finger.obj"/></geometry></collision>
  </link>
  <joint name="left_finger_joint" type="prismatic">
    <parent link="gripper_body"/><child link="left_finger"/>
    <origin xyz="0 0.0425 0.1" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.0425" effort="235" velocity="0.15"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>

  <link name="right_finger">
    <inertial>
      <origin xyz="0 0.0085 0.025" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.06833e-5" ixy="0" ixz="0" iyy="2.24333e-5" iyz="0" izz="2.28333e-6"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/finger.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/finger.obj"/></geometry></collision>
  </link>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="gripper_body"/><child link="right_finger"/>
    <origin xyz="0 -0.0425 0.1" rpy="0 0 3.141592653589793"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.0425" effort="235" velocity="0.15"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>

  <!-- Pads: GelSight Mini gel, 20.75 (x) x 4.5 (thickness, y) x 25.25 (z) mm, 2 mm rounded edges. -->
  <link name="left_pad">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="5.48167e-7" ixy="0" ixz="0" iyy="8.90100e-7" iyz="0" izz="3.75667e-7"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/pad.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/pad.obj"/></geometry></collision>
  </link>
  <joint name="left_pad_joint" type="fixed">
    <parent link="left_finger"/><child link="left_pad"/>
    <origin xyz="0 0.00225 0.04" rpy="0 0 0"/>
  </joint>

  <link name="right_pad">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="5.48167e-7" ixy="0" ixz="0" iyy="8.90100e-7" iyz="0" izz="3.75667e-7"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/pad.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/pad.obj"/></geometry></collision>
  </link>
  <joint name="right_pad_joint" type="fixed">
    <parent link="right_finger"/><child link="right_pad"/>
    <origin xyz="0 0.00225 0.04" rpy="0 0 0"/>
  </joint>

</robot>
