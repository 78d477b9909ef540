<?xml version="1.0"?>
<!--
  Universal Robots UR5, written from its published standard Denavit-Hartenberg parameters
  (Universal Robots, "DH parameters for calculations of kinematics and dynamics"):
    joint  d [m]      a [m]     alpha [rad]
    1      0.089159   0          pi/2
    2      0         -0.425      0
    3      0         -0.39225    0
    4      0.10915    0          pi/2
    5      0.09465    0         -pi/2
    6      0.0823     0          0
  Frame i = frame i-1 * Rz(q_i) * Tz(d_i) * Tx(a_i) * Rx(alpha_i); so the origin of joint i+1 in
  link i is xyz = (a_i, 0, d_i), rpy = (alpha_i, 0, 0). A third, standard industrial arm for the
  kinematics tests, not a product model (no meshes, no inertias).
-->
<robot name="ur5">
  <!-- Collision cylinders along the links: ASSUMED from the UR5's outer shape (radii 4-7.5 cm), so that
       the proximity rig and the safety layer have a surface to work on. -->
  <link name="base_link">
    <collision><origin xyz="0 0 0.0445" rpy="0 0 0"/><geometry><cylinder radius="0.075" length="0.089"/></geometry></collision>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" velocity="3.15" effort="150"/>
  </joint>
  <link name="shoulder_link"/>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" velocity="3.15" effort="150"/>
  </joint>
  <link name="upper_arm_link">
    <collision><origin xyz="-0.2125 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="0.425"/></geometry></collision>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" velocity="3.15" effort="150"/>
  </joint>
  <link name="forearm_link">
    <collision><origin xyz="-0.196125 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.39225"/></geometry></collision>
  </link>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" velocity="3.2" effort="28"/>
  </joint>
  <link name="wrist_1_link">
    <collision><origin xyz="0 0 0.054575" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.10915"/></geometry></collision>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" velocity="3.2" effort="28"/>
  </joint>
  <link name="wrist_2_link">
    <collision><origin xyz="0 0 0.047325" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.09465"/></geometry></collision>
  </link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" velocity="3.2" effort="28"/>
  </joint>
  <link name="wrist_3_link">
    <collision><origin xyz="0 0 0.04115" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.0823"/></geometry></collision>
  </link>
  <joint name="tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
</robot>
