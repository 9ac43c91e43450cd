<?xml version="1.0"?>
<robot name="train_011">
  <link name="base">
    <inertial><origin xyz="-0.04201 0.00000 0.24739" rpy="0 0 0"/><mass value="9.15383"/><inertia ixx="0.417771" ixy="0" ixz="0" iyy="0.423718" iyz="0" izz="0.358636"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.48885 0.48081 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.48885 0.48081 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.55508" rpy="0 0 0"/><geometry><box size="0.48885 0.48081 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.55508" rpy="0 0 0"/><geometry><box size="0.48885 0.48081 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.23290 0.28129" rpy="0 0 0"/><geometry><box size="0.48885 0.01500 0.56258"/></geometry></visual>
    <collision><origin xyz="0.00000 0.23290 0.28129" rpy="0 0 0"/><geometry><box size="0.48885 0.01500 0.56258"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.23290 0.28129" rpy="0 0 0"/><geometry><box size="0.48885 0.01500 0.56258"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.23290 0.28129" rpy="0 0 0"/><geometry><box size="0.48885 0.01500 0.56258"/></geometry></collision>
    <visual><origin xyz="-0.23692 0.00000 0.28129" rpy="0 0 0"/><geometry><box size="0.01500 0.48081 0.56258"/></geometry></visual>
    <collision><origin xyz="-0.23692 0.00000 0.28129" rpy="0 0 0"/><geometry><box size="0.01500 0.48081 0.56258"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06124" rpy="0 0 0"/><geometry><box size="0.48885 0.48081 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06124" rpy="0 0 0"/><geometry><box size="0.48885 0.48081 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.23840 0.24317" rpy="0 0 0"/><mass value="1.72485"/><inertia ixx="0.066118" ixy="0" ixz="0" iyy="0.033472" iyz="0" izz="0.032710"/></inertial>
    <visual><origin xyz="0.00750 0.23840 0.24317" rpy="0 0 0"/><geometry><box size="0.01500 0.47681 0.48233"/></geometry></visual>
    <collision><origin xyz="0.00750 0.23840 0.24317" rpy="0 0 0"/><geometry><box size="0.01500 0.47681 0.48233"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01685 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02111"/><inertia ixx="0.000006" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000006"/></inertial>
    <visual><origin xyz="0.01685 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01688" length="0.03370"/></geometry></visual>
    <collision><origin xyz="0.01685 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01688" length="0.03370"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.24442 -0.24040 0.06124" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.40345 0.24892" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
