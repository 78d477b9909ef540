<?xml version="1.0"?>
<!--
  A 5-DOF arm in the shape of the SIA "Lingxi" (Г│╣Х°╔) EOD robot arm, the slave of Gong et al. 2018.

  The paper gives the joint roles, not the dimensions. Joint roles (paper's joint-group analogy):
    1 base_yaw        "shoulder" yaw   (shoulder group)
    2 shoulder_pitch  shoulder pitch   (shoulder group)
    3 elbow_pitch     elbow pitch      (elbow group)
    4 wrist_pitch     wrist pitch      (wrist group)
    5 wrist_roll      wrist roll       (wrist group)
  plus a gripper whose opening the mapping does not drive (paper section 2).

  ASSUMPTIONS (ours, not published): every length, radius, limit and velocity below.
    - base to shoulde<?xml version="1.0"?>
<!--
  Kinova JACO2 6-DOF (curved wrist, j2n6s300 class), a wheelchair-mounted assistive arm, written
  from Kinova's published classic DH table (JACO2 6 DOF advanced specification guide):
    D1 = 0.2755, D2 = 0.4100, D3 = 0.2073, D4 = D5 = 0.0741, D6 = 0.1600, e2 = 0.0098 m`,
    wrist bend aa = 30 deg: d4b = D3 + sa/s2a D4, d5b = sa/s2a (D4 + D5), d6b = sa/s2a D5 + D6;
    rows (alpha, a, d): (pi/2, 0, D1) (pi, D2, 0) (pi/2, 0, -e2) (ЪЪЪЪЪЪЪЪЪЪ2aa, 0, -d4b) (2aa, 0, -d5b) (pi, 0, -d6b);
    Kinovaq6 + 90 deg.
  Each joint rotates about the z axis of DH frame i-1; the fixed part of each DH row (with the
  angle offset) is tend frame, D6 past the wrist).
-->
<robot name="jaco2">
  <link name="base_link">
    <collision><origin xyz="0 0 0.078" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.156"/></geometry></collision>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    оооооооооооооооооооооооооооооооооооооr 0.о