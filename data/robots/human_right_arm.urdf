<?xml version="1.0"?>
<!--
  The operator's right arm as the master: 7 revolute joints in the paper's order (Gong et al.
  2018, Fig. 2a). Frames: REP-103, x forward, y left, z up; base "shoulder" = the right
  glenohumeral joint centre, aligned with the robot base frame.

  Zero pose: upper arm horizontal pointing forward, elbow straight, elbow flexion plane vertical,
  palm down (back of the hand up, thumb to the left).
    q1 shoulder_pitch  axis -y: positive raises the elbow above the shoulder
    q2 shoulder_yaw    axis -z: positive swings the upper arm to the right (clockwise seen from
                       above); the same sign as the slave's base yaw
    q3 upper_arm_roll  axis -x (upper arm): with the elbow at 90 deg, 0 -> pi/2 turns the forearm
                       from pointing up to pointing left (counter-clockwise as the operator sees it)
    q4 elbow_pitch     axis -y: positive (flexion) lifts the forearm
    q5 forearm_roll    axis +x (forearm): positive = supination (palm down -> thumb up)
    q6 wrist_pitch     axis -y: positive lifts the hand (extension with the palm down)
    q7 wrist_yaw       axis -z: positive turns the hand to the right (ulnar deviation)

  Lengths for stature H = 1.70 m (Drillis and Contini segment ratios, as tabulated by Winter,
  Biomechanics and Motor Control of Human Movement, Table 4.1): upper arm 0.186 H = 0.3162 m,
  forearm 0.146 H = 0.2482 m, hand 0.108 H = 0.1836 m. The tip link "palm" is the palm centre,
  half a hand length (0.0918 m) past the wrist. Another stature scales every length by H / 1.70.

  Position limits, normal active range of motion:
    q1 flexion 180, extension 60 (AAOS 1965), measured from the arm hanging down: [-150, 90] deg
    q2 horizontal abduction 45, horizontal adduction 135 from the arm abducted 90 (AAOS):
       from straight ahead, [-45 (left), 135 (right)] deg
    q3 medial rotation 95, lateral rotation 80 (Kapandji, The Physiology of the Joints, vol. 1);
       the paper's motions need 90 deg of medial rotation, which the AAOS 70 would not allow:
       [-80, 95] deg
    q4 elbow flexion 150, extension 0 (AAOS): [0, 150] deg
    q5 pronation 80, supination 80 (AAOS), measured from the thumb-up neutral, which is q5 = 90 deg
       here (q5 = 0 is palm down, i.e. 90 deg of pronation): [10, 170] deg; the pronation end is
       widened to -10 deg so that the palm-down zero pose, reached in practice with a little
       shoulder rotation, lies inside: [-10, 170] deg
    q6 wrist flexion 80, extension 70 (AAOS): [-80, 70] deg
    q7 radial deviation 20, ulnar deviation 30 (AAOS): [-20, 30] deg
  Velocity limits are not anatomical data: 10 rad/s, above the fastest deliberate arm motions.
-->
<robot name="human_right_arm">
  <link name="shoulder"/>
  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder"/><child link="shoulder_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.6180" upper="1.5708" velocity="10" effort="0"/>
  </joint>
  <link name="shoulder_pitch_link"/>
  <joint name="shoulder_yaw" type="revolute">
    <parent link="shoulder_pitch_link"/><child link="shoulder_yaw_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.7854" upper="2.3562" velocity="10" effort="0"/>
  </joint>
  <link name="shoulder_yaw_link"/>
  <joint name="upper_arm_roll" type="revolute">
    <parent link="shoulder_yaw_link"/><child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.3963" upper="1.6581" velocity="10" effort="0"/>
  </joint>
  <link name="upper_arm">
    <collision>
      <origin xyz="0.1581 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.3162"/></geometry>
    </collision>
  </link>
  <joint name="elbow_pitch" type="revolute">
    <parent link="upper_arm"/><child link="elbow_link"/>
    <origin xyz="0.3162 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.6180" velocity="10" effort="0"/>
  </joint>
  <link name="elbow_link"/>
  <joint name="forearm_roll" type="revolute">
    <parent link="elbow_link"/><child link="forearm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1745" upper="2.9671" velocity="10" effort="0"/>
  </joint>
  <link name="forearm">
    <collision>
      <origin xyz="0.1241 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.2482"/></geometry>
    </collision>
  </link>
  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm"/><child link="wrist_link"/>
    <origin xyz="0.2482 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.3963" upper="1.2217" velocity="10" effort="0"/>
  </joint>
  <link name="wrist_link"/>
  <joint name="wrist_yaw" type="revolute">
    <parent link="wrist_link"/><child link="hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.3491" upper="0.5236" velocity="10" effort="0"/>
  </joint>
  <link name="hand"/>
  <joint name="palm_point" type="fixed">
    <parent link="hand"/><child link="palm"/>
    <origin xyz="0.0918 0 0" rpy="0 0 0"/>
  </joint>
  <link name="palm"/>
</robot>
