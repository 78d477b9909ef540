<?xml version="1.0"?>
<!--
  Kinova JACO2 6-DOF (curved wrist, j2n6s300 class), a wheelchair-mounted assistive arm, written
  from Kinova's published classic DH table (JACO2 6 DOF advanced specification guide):
    D1 = 0.2755, D2 = 0.4100, D3 = 0.2073, D4 = D5 = 0.0741, D6 = 0.1600, e2 = 0.0098 m,
    wrist bend aa = 30 deg: d4b = D3 + sa/s2a D4, d5b = sa/s2a (D4 + D5), d6b = sa/s2a D5 + D6;
    rows (alpha, a, d): (pi/2, 0, D1) (pi, D2, 0) (pi/2, 0, -e2) (2aa, 0, -d4b) (2aa, 0, -d5b) (pi, 0, -d6b);
    Kinova's joint angles q to DH angles: -q1, q2 - 90, q3 + 90, q4, q5 - 180, q6 + 90 deg.
  Each joint rotates about the z axis of DH frame i-1; the fixed part of each DH row (with the
  angle offset) is the next joint's origin. So the joint values here are Kinova's own angles.
  Limits: joints 2 and 3 as Kinova's (47-313 and 19-341 deg); joints 1, 4, 5, 6 turn without end
  on the real arm and are bounded to +-2 pi here (ASSUMPTION: every tool needs finite limits).
  Velocities: 36 deg/s (joints 1-3) and 48 deg/s (4-6), Kinova's maximum joint speeds.
  Collision cylinders (radius ~ 4 cm) along the links: ASSUMED from the arm's outer shape; the
  gripper's fingers are not modelled (the tool point is the DH end frame, D6 past the wrist).
-->
<robot name="jaco2">
  <link name="base_link">
    <collision><origin xyz="0 0 0.078" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.156"/></geometry></collision>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-6.2832" upper="6.2832" velocity="0.628" effort="40"/>
  </joint>
  <link name="link_1">
    <collision><origin xyz="0 0 0.13775" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.2755"/></geometry></collision>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0.2755" rpy="1.5707963267949 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.8200" upper="5.4630" velocity="0.628" effort="80"/>
  </joint>
  <link name="link_2">
    <collision><origin xyz="0 -0.205 0" rpy="0 1.5707963267949 -1.5707963267949"/><geometry><cylinder radius="0.045" length="0.41"/></geometry></collision>
  </link>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 -0.41 0" rpy="3.14159265358979 0 -1.5707963267949"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.3320" upper="5.9520" velocity="0.628" effort="40"/>
  </joint>
  <link name="link_3"></link>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 -0.0098" rpy="1.5707963267949 0 1.5707963267949"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" velocity="0.837" effort="20"/>
  </joint>
  <link name="link_4">
    <collision><origin xyz="0 0 -0.125040827473476" rpy="0 3.14159265358979 0"/><geometry><cylinder radius="0.04" length="0.250081654947"/></geometry></collision>
  </link>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 -0.250081654946951" rpy="1.0471975511966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" velocity="0.837" effort="20"/>
  </joint>
  <link name="link_5">
    <collision><origin xyz="0 0 -0.0427816549469513" rpy="0 3.14159265358979 -3.14159265358979"/><geometry><cylinder radius="0.035" length="0.0855633098939"/></geometry></collision>
  </link>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 -0.0855633098939025" rpy="1.0471975511966 0 -3.14159265358979"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" velocity="0.837" effort="20"/>
  </joint>
  <link name="link_6">
    <collision><origin xyz="0 0 -0.101390827473476" rpy="0 3.14159265358979 0"/><geometry><cylinder radius="0.035" length="0.202781654947"/></geometry></collision>
  </link>
  <joint name="tool_fixed" type="fixed">
    <parent link="link_6"/>
    <child link="tool_link"/>
    <origin xyz="0 0 -0.202781654946951" rpy="3.14159265358979 0 1.5707963267949"/>
  </joint>
  <link name="tool_link"/>
</robot>
