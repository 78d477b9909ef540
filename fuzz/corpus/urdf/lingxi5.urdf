<?xml version="1.0"?>
<!--
  A 5-DOF arm in the shape of the SIA "Lingxi" (灵蜥) EOD robot arm, the slave of Gong et al. 2018.

  The paper gives the joint roles, not the dimensions. Joint roles (paper's joint-group analogy):
    1 base_yaw        "shoulder" yaw   (shoulder group)
    2 shoulder_pitch  shoulder pitch   (shoulder group)
    3 elbow_pitch     elbow pitch      (elbow group)
    4 wrist_pitch     wrist pitch      (wrist group)
    5 wrist_roll      wrist roll       (wrist group)
  plus a gripper whose opening the mapping does not drive (paper section 2).

  ASSUMPTIONS (ours, not published): every length, radius, limit and velocity below.
    - base to shoulder 0.20 m, upper arm 0.60 m, forearm 0.55 m, wrist pitch to roll 0.08 m,
      roll to gripper centre 0.15 m: 1.38 m reach from the shoulder (SPEC: 1.2-1.5 m; the paper's
      Fig. 8 wall at x = -1000 mm implies more than 1 m).
    - link radius 0.05 m (collision cylinders; the proximity sensors sit on these surfaces).
    - zero pose = the human zero pose: upper arm and forearm straight ahead (+x), horizontal.
    - signs: shoulder, elbow and wrist pitch positive lift the distal link (axis -y), as for the
      human model. Base yaw positive turns the arm to the right, clockwise seen from above
      (axis -z): the paper's Table 1 sends the upper-arm roll that turns the forearm to the left
      to negative base yaw, and shoulder yaw to base yaw with k = +1; with this sign both agree
      with the human model (docs/conventions.md).
    - limits chosen so that the Table 1 outputs over the habitual workspace are reachable.
  Frames follow REP-103: x forward, y left, z up; base_link is the mount on the wheelchair.
-->
<robot name="lingxi5">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="base_yaw" type="revolute">
    <parent link="base_link"/><child link="turret_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.967" upper="2.967" velocity="1.0" effort="120"/>
  </joint>
  <link name="turret_link">
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_pitch" type="revolute">
    <parent link="turret_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.20" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.571" upper="2.618" velocity="1.0" effort="120"/>
  </joint>
  <link name="upper_arm_link">
    <collision>
      <origin xyz="0.30 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.60"/></geometry>
    </collision>
  </link>
  <joint name="elbow_pitch" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0.60 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.618" upper="2.618" velocity="1.2" effort="80"/>
  </joint>
  <link name="forearm_link">
    <collision>
      <origin xyz="0.275 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.55"/></geometry>
    </collision>
  </link>
  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm_link"/><child link="wrist_link"/>
    <origin xyz="0.55 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.094" upper="2.094" velocity="1.5" effort="30"/>
  </joint>
  <link name="wrist_link">
    <collision>
      <origin xyz="0.04 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="wrist_roll" type="revolute">
    <parent link="wrist_link"/><child link="gripper_link"/>
    <origin xyz="0.08 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1416" upper="3.1416" velocity="2.0" effort="20"/>
  </joint>
  <link name="gripper_link">
    <collision>
      <origin xyz="0.075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.15"/></geometry>
    </collision>
  </link>
  <joint name="tool_fixed" type="fixed">
    <parent link="gripper_link"/><child link="tool_link"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
  </joint>
  <!-- The end effector point: the centre between the gripper fingers. -->
  <link name="tool_link"/>
</robot>
