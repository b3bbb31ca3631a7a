<?xml version="1.0"?>
<!--
  Universal Robots UR5 (CB3): kinematics only (no inertia, visual or collision), written by hand for
  screwik from the manufacturer's published Denavit-Hartenberg parameters (Universal Robots, "DH
  parameters for calculations of kinematics and dynamics", support article):
    d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823 m,
    alpha = [pi/2, 0, 0, pi/2, -pi/2, 0].
  Limits from the UR5 technical specifications: working range +-360 deg and speed 180 deg/s on every
  joint; effort is the nominal torque of the joint sizes (150 N m base, shoulder, elbow; 28 N m wrists).

  Frames. "base" is UR's base frame (the one the controller reports poses in, DH frame 0); the root
  "base_link" is the ROS convention, "base" turned by pi about z. At the zero configuration every
  link frame is parallel to "base", so the joint axes read off directly: z, -y, -y, -y, -z, -y
  (the DH z axes z0..z5), each joint frame placed on its axis. "tool0" is DH frame 6: the tool
  flange, z pointing out of it. In UR's base frame the flange at zero is at
  (a2 + a3, -(d4 + d6), d1 - d5) = (-0.81725, -0.19145, -0.005491) m.

  Chains: base_link -> tool0 (ROS base convention, the default: root and only leaf) or
  base -> tool0 (UR's base convention).
-->
<robot name="ur5">
  <link name="base_link"/>
  <link name="base"/>
  <link name="shoulder_link"/>
  <link name="upper_arm_link"/>
  <link name="forearm_link"/>
  <link name="wrist_1_link"/>
  <link name="wrist_2_link"/>
  <link name="wrist_3_link"/>
  <link name="tool0"/>

  <joint name="base_link-base_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 -0.10915 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 -0.09465" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <!-- DH frame 6 at zero: x along base x, y along base z, z along base -y (out of the flange). -->
  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 -0.0823 0" rpy="1.5707963267948966 0 0"/>
  </joint>
</robot>
