<?xml version="1.0"?>
<robot name="train_010">
  <link name="base">
    <inertial><origin xyz="-0.03662 0.00000 0.21078" rpy="0 0 0"/><mass value="6.80357"/><inertia ixx="0.273645" ixy="0" ixz="0" iyy="0.197228" iyz="0" izz="0.224005"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.36077 0.51472 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.36077 0.51472 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.45909" rpy="0 0 0"/><geometry><box size="0.36077 0.51472 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.45909" rpy="0 0 0"/><geometry><box size="0.36077 0.51472 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.24986 0.23330" rpy="0 0 0"/><geometry><box size="0.36077 0.01500 0.46659"/></geometry></visual>
    <collision><origin xyz="0.00000 0.24986 0.23330" rpy="0 0 0"/><geometry><box size="0.36077 0.01500 0.46659"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.24986 0.23330" rpy="0 0 0"/><geometry><box size="0.36077 0.01500 0.46659"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.24986 0.23330" rpy="0 0 0"/><geometry><box size="0.36077 0.01500 0.46659"/></geometry></collision>
    <visual><origin xyz="-0.17289 0.00000 0.23330" rpy="0 0 0"/><geometry><box size="0.01500 0.51472 0.46659"/></geometry></visual>
    <collision><origin xyz="-0.17289 0.00000 0.23330" rpy="0 0 0"/><geometry><box size="0.01500 0.51472 0.46659"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09577" rpy="0 0 0"/><geometry><box size="0.36077 0.51472 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09577" rpy="0 0 0"/><geometry><box size="0.36077 0.51472 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.25536 0.17791" rpy="0 0 0"/><mass value="1.34762"/><inertia ixx="0.043193" ixy="0" ixz="0" iyy="0.013926" iyz="0" izz="0.029318"/></inertial>
    <visual><origin xyz="0.00750 0.25536 0.17791" rpy="0 0 0"/><geometry><box size="0.01500 0.51072 0.35182"/></geometry></visual>
    <collision><origin xyz="0.00750 0.25536 0.17791" rpy="0 0 0"/><geometry><box size="0.01500 0.51072 0.35182"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03504 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01731"/><inertia ixx="0.000019" ixy="0" ixz="0" iyy="0.000022" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.04186 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01240 0.01240 0.11515"/></geometry></visual>
    <collision><origin xyz="0.04186 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01240 0.01240 0.11515"/></geometry></collision>
    <visual><origin xyz="0.01783 0.00000 0.04517" rpy="0 0 0"/><geometry><box size="0.03566 0.00992 0.00992"/></geometry></visual>
    <collision><origin xyz="0.01783 0.00000 0.04517" rpy="0 0 0"/><geometry><box size="0.03566 0.00992 0.00992"/></geometry></collision>
    <visual><origin xyz="0.01783 0.00000 -0.04517" rpy="0 0 0"/><geometry><box size="0.03566 0.00992 0.00992"/></geometry></visual>
    <collision><origin xyz="0.01783 0.00000 -0.04517" rpy="0 0 0"/><geometry><box size="0.03566 0.00992 0.00992"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.18039 -0.25736 0.09577" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.45220 0.16465" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
