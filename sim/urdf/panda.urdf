<?xml version="1.0"?>
<!--
  Franka Emika Panda for shelfplan's simulation, written from published parameters
  (../../docs/sim.md lists the sources):
  - kinematics: Franka's modified Denavit-Hartenberg table. Joint i has origin
    xyz = (a_{i-1}, 0, 0) + RotX(alpha_{i-1}) * (0, 0, d_i), rpy = (alpha_{i-1}, 0, 0), axis z;
  - joint position, velocity and torque limits: Franka's datasheet;
  - link masses and centres of mass: the identified parameters of Gaz et al. (RA-L 2019).
    Their inertia tensors are not used: ours are diagonal, in axes parallel to the link frame,
    estimated from the collision shapes with the identified masses, so that the Bullet model
    (which needs principal axes) and shelfplan's own dynamics (sim/robot_model.h) agree exactly;
  - collision shapes: cylinders, spheres and boxes that enclose each link.
  The hand carries long finger extensions (as in the reference's experiments) so that it reaches
  into the shelf: each finger is 0.12 m long from the finger joint, its tip 0.1784 m below the
  hand base. The frame panda_tcp sits at the centre of the closed fingertips, z pointing out of
  the tips (the approach direction), y along the finger opening.
  Finger joints: q = 0 closed, 0.04 m open (each).
-->
<robot name="panda">
  <link name="panda_link0">
    <inertial>
      <origin xyz="-0.041 0 0.05" rpy="0 0 0"/>
      <mass value="0.630"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/>
    </inertial>
    <collision>
      <origin xyz="-0.04 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.14"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0.003875 0.002081 -0.04762" rpy="0 0 0"/>
      <mass value="4.971"/>
      <inertia ixx="0.0210" ixy="0" ixz="0" iyy="0.0210" iyz="0" izz="0.0090"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.10" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="-0.003141 -0.02872 0.003495" rpy="0 0 0"/>
      <mass value="0.647"/>
      <inertia ixx="0.0030" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0030"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.10 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.17"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.027518 0.039252 -0.066502" rpy="0 0 0"/>
      <mass value="3.229"/>
      <inertia ixx="0.0110" ixy="0" ixz="0" iyy="0.0110" iyz="0" izz="0.0058"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0825 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.05317 0.104419 0.027454" rpy="0 0 0"/>
      <mass value="3.588"/>
      <inertia ixx="0.0110" ixy="0" ixz="0" iyy="0.0060" iyz="0" izz="0.0110"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0825 0.07 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.14"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="-0.011953 0.041065 -0.038437" rpy="0 0 0"/>
      <mass value="1.226"/>
      <inertia ixx="0.0080" ixy="0" ixz="0" iyy="0.0080" iyz="0" izz="0.0015"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.08 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.06 0.05 0.10"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.060149 -0.014117 -0.010517" rpy="0 0 0"/>
      <mass value="1.667"/>
      <inertia ixx="0.0020" ixy="0" ixz="0" iyy="0.0035" iyz="0" izz="0.0035"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0.010517 -0.004252 0.061597" rpy="0 0 0"/>
      <mass value="0.736"/>
      <inertia ixx="0.0010" ixy="0" ixz="0" iyy="0.0010" iyz="0" izz="0.0008"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
    </collision>
  </link>

  <!-- Flange 0.107 m along link 7's z; the hand is mounted rotated -pi/4 about it. -->
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0.107" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="panda_hand">
    <inertial>
      <origin xyz="-0.01 0 0.03" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.0027" ixy="0" ixz="0" iyy="0.00047" iyz="0" izz="0.00265"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.028" rpy="0 0 0"/>
      <geometry><box size="0.06 0.20 0.056"/></geometry>
    </collision>
  </link>

  <!-- Extended fingers: 0.02 (x) by 0.015 (y) by 0.12 (z) boxes; inner faces at y = +-q. -->
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" effort="70" velocity="0.2"/>
  </joint>
  <link name="panda_leftfinger">
    <inertial>
      <origin xyz="0 0.0075 0.06" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00006" ixy="0" ixz="0" iyy="0.00006" iyz="0" izz="0.00001"/>
    </inertial>
    <collision>
      <origin xyz="0 0.0075 0.06" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.12"/></geometry>
    </collision>
  </link>

  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" effort="70" velocity="0.2"/>
  </joint>
  <link name="panda_rightfinger">
    <inertial>
      <origin xyz="0 -0.0075 0.06" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00006" ixy="0" ixz="0" iyy="0.00006" iyz="0" izz="0.00001"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.0075 0.06" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.12"/></geometry>
    </collision>
  </link>

  <!-- Tool centre point: centre of the closed fingertips (massless frame). -->
  <joint name="panda_tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_tcp"/>
    <origin xyz="0 0 0.1784" rpy="0 0 0"/>
  </joint>
  <link name="panda_tcp"/>
</robot>
