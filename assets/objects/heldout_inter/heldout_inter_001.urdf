<?xml version="1.0"?>
<robot name="heldout_inter_001">
  <link name="base">
    <inertial><origin xyz="-0.04292 0.00000 0.24742" rpy="0 0 0"/><mass value="8.81670"/><inertia ixx="0.547232" ixy="0" ixz="0" iyy="0.331247" iyz="0" izz="0.402926"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35668 0.64899 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35668 0.64899 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.56138" rpy="0 0 0"/><geometry><box size="0.35668 0.64899 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.56138" rpy="0 0 0"/><geometry><box size="0.35668 0.64899 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.31699 0.28444" rpy="0 0 0"/><geometry><box size="0.35668 0.01500 0.56888"/></geometry></visual>
    <collision><origin xyz="0.00000 0.31699 0.28444" rpy="0 0 0"/><geometry><box size="0.35668 0.01500 0.56888"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.31699 0.28444" rpy="0 0 0"/><geometry><box size="0.35668 0.01500 0.56888"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.31699 0.28444" rpy="0 0 0"/><geometry><box size="0.35668 0.01500 0.56888"/></geometry></collision>
    <visual><origin xyz="-0.17084 0.00000 0.28444" rpy="0 0 0"/><geometry><box size="0.01500 0.64899 0.56888"/></geometry></visual>
    <collision><origin xyz="-0.17084 0.00000 0.28444" rpy="0 0 0"/><geometry><box size="0.01500 0.64899 0.56888"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.04941" rpy="0 0 0"/><geometry><box size="0.35668 0.64899 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.04941" rpy="0 0 0"/><geometry><box size="0.35668 0.64899 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.32249 0.25224" rpy="0 0 0"/><mass value="2.42100"/><inertia ixx="0.134464" ixy="0" ixz="0" iyy="0.050579" iyz="0" izz="0.083975"/></inertial>
    <visual><origin xyz="0.00750 0.32249 0.25224" rpy="0 0 0"/><geometry><box size="0.01500 0.64499 0.50048"/></geometry></visual>
    <collision><origin xyz="0.00750 0.32249 0.25224" rpy="0 0 0"/><geometry><box size="0.01500 0.64499 0.50048"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01691 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03614"/><inertia ixx="0.000053" ixy="0" ixz="0" iyy="0.000056" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.01691 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03383 0.01153 0.13239"/></geometry></visual>
    <collision><origin xyz="0.01691 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03383 0.01153 0.13239"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.17834 -0.32449 0.04941" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.62999 0.25224" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
