<?xml version="1.0"?>
<robot name="heldout_intra_001">
  <link name="base">
    <inertial><origin xyz="-0.03606 0.00000 0.25820" rpy="0 0 0"/><mass value="10.32760"/><inertia ixx="0.471865" ixy="0" ixz="0" iyy="0.452413" iyz="0" izz="0.400534"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47053 0.49396 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47053 0.49396 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.54411" rpy="0 0 0"/><geometry><box size="0.47053 0.49396 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.54411" rpy="0 0 0"/><geometry><box size="0.47053 0.49396 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.23948 0.27581" rpy="0 0 0"/><geometry><box size="0.47053 0.01500 0.55161"/></geometry></visual>
    <collision><origin xyz="0.00000 0.23948 0.27581" rpy="0 0 0"/><geometry><box size="0.47053 0.01500 0.55161"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.23948 0.27581" rpy="0 0 0"/><geometry><box size="0.47053 0.01500 0.55161"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.23948 0.27581" rpy="0 0 0"/><geometry><box size="0.47053 0.01500 0.55161"/></geometry></collision>
    <visual><origin xyz="-0.22776 0.00000 0.27581" rpy="0 0 0"/><geometry><box size="0.01500 0.49396 0.55161"/></geometry></visual>
    <collision><origin xyz="-0.22776 0.00000 0.27581" rpy="0 0 0"/><geometry><box size="0.01500 0.49396 0.55161"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.10195" rpy="0 0 0"/><geometry><box size="0.47053 0.49396 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.10195" rpy="0 0 0"/><geometry><box size="0.47053 0.49396 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.31928" rpy="0 0 0"/><geometry><box size="0.47053 0.49396 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.31928" rpy="0 0 0"/><geometry><box size="0.47053 0.49396 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.22433 0.00000 -0.03106" rpy="0 0 0"/><mass value="3.94831"/><inertia ixx="0.082553" ixy="0" ixz="0" iyy="0.078253" iyz="0" izz="0.134920"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.45996 0.19833"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.45996 0.19833"/></geometry></collision>
    <visual><origin xyz="-0.23026 0.00000 -0.08367" rpy="0 0 0"/><geometry><box size="0.43053 0.45396 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23026 0.00000 -0.08367" rpy="0 0 0"/><geometry><box size="0.43053 0.45396 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23026 0.21948 0.00000" rpy="0 0 0"/><geometry><box size="0.43053 0.01500 0.18233"/></geometry></visual>
    <collision><origin xyz="-0.23026 0.21948 0.00000" rpy="0 0 0"/><geometry><box size="0.43053 0.01500 0.18233"/></geometry></collision>
    <visual><origin xyz="-0.23026 -0.21948 0.00000" rpy="0 0 0"/><geometry><box size="0.43053 0.01500 0.18233"/></geometry></visual>
    <collision><origin xyz="-0.23026 -0.21948 0.00000" rpy="0 0 0"/><geometry><box size="0.43053 0.01500 0.18233"/></geometry></collision>
    <visual><origin xyz="-0.43803 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.45396 0.18233"/></geometry></visual>
    <collision><origin xyz="-0.43803 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.45396 0.18233"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02183 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02315"/><inertia ixx="0.000006" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000006"/></inertial>
    <visual><origin xyz="0.02183 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01553" length="0.04366"/></geometry></visual>
    <collision><origin xyz="0.02183 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01553" length="0.04366"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.22433 0.00000 -0.03106" rpy="0 0 0"/><mass value="3.94831"/><inertia ixx="0.082553" ixy="0" ixz="0" iyy="0.078253" iyz="0" izz="0.134920"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.45996 0.19833"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.45996 0.19833"/></geometry></collision>
    <visual><origin xyz="-0.23026 0.00000 -0.08367" rpy="0 0 0"/><geometry><box size="0.43053 0.45396 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23026 0.00000 -0.08367" rpy="0 0 0"/><geometry><box size="0.43053 0.45396 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23026 0.21948 0.00000" rpy="0 0 0"/><geometry><box size="0.43053 0.01500 0.18233"/></geometry></visual>
    <collision><origin xyz="-0.23026 0.21948 0.00000" rpy="0 0 0"/><geometry><box size="0.43053 0.01500 0.18233"/></geometry></collision>
    <visual><origin xyz="-0.23026 -0.21948 0.00000" rpy="0 0 0"/><geometry><box size="0.43053 0.01500 0.18233"/></geometry></visual>
    <collision><origin xyz="-0.23026 -0.21948 0.00000" rpy="0 0 0"/><geometry><box size="0.43053 0.01500 0.18233"/></geometry></collision>
    <visual><origin xyz="-0.43803 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.45396 0.18233"/></geometry></visual>
    <collision><origin xyz="-0.43803 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.45396 0.18233"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.02067 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03189"/><inertia ixx="0.000009" ixy="0" ixz="0" iyy="0.000009" iyz="0" izz="0.000009"/></inertial>
    <visual><origin xyz="0.02067 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01873" length="0.04133"/></geometry></visual>
    <collision><origin xyz="0.02067 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01873" length="0.04133"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.23526 0.00000 0.21061" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.36595" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.02543" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.23526 0.00000 0.42795" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.36595" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 -0.03140" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
