<?xml version="1.0"?>
<robot name="heldout_intra_015">
  <link name="base">
    <inertial><origin xyz="-0.03900 0.00000 0.25750" rpy="0 0 0"/><mass value="7.04770"/><inertia ixx="0.327591" ixy="0" ixz="0" iyy="0.273426" iyz="0" izz="0.199824"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35214 0.46501 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35214 0.46501 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.57693" rpy="0 0 0"/><geometry><box size="0.35214 0.46501 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.57693" rpy="0 0 0"/><geometry><box size="0.35214 0.46501 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.22500 0.29221" rpy="0 0 0"/><geometry><box size="0.35214 0.01500 0.58443"/></geometry></visual>
    <collision><origin xyz="0.00000 0.22500 0.29221" rpy="0 0 0"/><geometry><box size="0.35214 0.01500 0.58443"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.22500 0.29221" rpy="0 0 0"/><geometry><box size="0.35214 0.01500 0.58443"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.22500 0.29221" rpy="0 0 0"/><geometry><box size="0.35214 0.01500 0.58443"/></geometry></collision>
    <visual><origin xyz="-0.16857 0.00000 0.29221" rpy="0 0 0"/><geometry><box size="0.01500 0.46501 0.58443"/></geometry></visual>
    <collision><origin xyz="-0.16857 0.00000 0.29221" rpy="0 0 0"/><geometry><box size="0.01500 0.46501 0.58443"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.04324" rpy="0 0 0"/><geometry><box size="0.35214 0.46501 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.04324" rpy="0 0 0"/><geometry><box size="0.35214 0.46501 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.23050 0.26309" rpy="0 0 0"/><mass value="1.80549"/><inertia ixx="0.073003" ixy="0" ixz="0" iyy="0.041060" iyz="0" izz="0.032010"/></inertial>
    <visual><origin xyz="0.00750 -0.23050 0.26309" rpy="0 0 0"/><geometry><box size="0.01500 0.46101 0.52219"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.23050 0.26309" rpy="0 0 0"/><geometry><box size="0.01500 0.46101 0.52219"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01975 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03040"/><inertia ixx="0.000008" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000008"/></inertial>
    <visual><origin xyz="0.01975 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01871" length="0.03950"/></geometry></visual>
    <collision><origin xyz="0.01975 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01871" length="0.03950"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.17607 0.23250 0.04324" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.39706 0.31027" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
