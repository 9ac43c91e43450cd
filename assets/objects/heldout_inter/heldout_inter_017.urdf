<?xml version="1.0"?>
<robot name="heldout_inter_017">
  <link name="base">
    <inertial><origin xyz="-0.03683 0.00000 0.25895" rpy="0 0 0"/><mass value="9.34535"/><inertia ixx="0.526446" ixy="0" ixz="0" iyy="0.386364" iyz="0" izz="0.337424"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35595 0.55369 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35595 0.55369 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.60030" rpy="0 0 0"/><geometry><box size="0.35595 0.55369 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.60030" rpy="0 0 0"/><geometry><box size="0.35595 0.55369 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.26935 0.30390" rpy="0 0 0"/><geometry><box size="0.35595 0.01500 0.60780"/></geometry></visual>
    <collision><origin xyz="0.00000 0.26935 0.30390" rpy="0 0 0"/><geometry><box size="0.35595 0.01500 0.60780"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.26935 0.30390" rpy="0 0 0"/><geometry><box size="0.35595 0.01500 0.60780"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.26935 0.30390" rpy="0 0 0"/><geometry><box size="0.35595 0.01500 0.60780"/></geometry></collision>
    <visual><origin xyz="-0.17047 0.00000 0.30390" rpy="0 0 0"/><geometry><box size="0.01500 0.55369 0.60780"/></geometry></visual>
    <collision><origin xyz="-0.17047 0.00000 0.30390" rpy="0 0 0"/><geometry><box size="0.01500 0.55369 0.60780"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.05370" rpy="0 0 0"/><geometry><box size="0.35595 0.55369 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.05370" rpy="0 0 0"/><geometry><box size="0.35595 0.55369 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.19889" rpy="0 0 0"/><geometry><box size="0.35595 0.55369 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.19889" rpy="0 0 0"/><geometry><box size="0.35595 0.55369 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.16638 0.00000 -0.02181" rpy="0 0 0"/><mass value="2.65580"/><inertia ixx="0.063297" ixy="0" ixz="0" iyy="0.027764" iyz="0" izz="0.084013"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51969 0.12619"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51969 0.12619"/></geometry></collision>
    <visual><origin xyz="-0.17297 0.00000 -0.04759" rpy="0 0 0"/><geometry><box size="0.31595 0.51369 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17297 0.00000 -0.04759" rpy="0 0 0"/><geometry><box size="0.31595 0.51369 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17297 0.24935 0.00000" rpy="0 0 0"/><geometry><box size="0.31595 0.01500 0.11019"/></geometry></visual>
    <collision><origin xyz="-0.17297 0.24935 0.00000" rpy="0 0 0"/><geometry><box size="0.31595 0.01500 0.11019"/></geometry></collision>
    <visual><origin xyz="-0.17297 -0.24935 0.00000" rpy="0 0 0"/><geometry><box size="0.31595 0.01500 0.11019"/></geometry></visual>
    <collision><origin xyz="-0.17297 -0.24935 0.00000" rpy="0 0 0"/><geometry><box size="0.31595 0.01500 0.11019"/></geometry></collision>
    <visual><origin xyz="-0.32345 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51369 0.11019"/></geometry></visual>
    <collision><origin xyz="-0.32345 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51369 0.11019"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01516 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02338"/><inertia ixx="0.000006" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000006"/></inertial>
    <visual><origin xyz="0.01516 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01872" length="0.03032"/></geometry></visual>
    <collision><origin xyz="0.01516 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01872" length="0.03032"/></geometry></collision>
  </link>
  <link name="door_1">
    <inertial><origin xyz="0.00750 0.27485 0.19695" rpy="0 0 0"/><mass value="1.60747"/><inertia ixx="0.060841" ixy="0" ixz="0" iyy="0.020395" iyz="0" izz="0.040506"/></inertial>
    <visual><origin xyz="0.00750 0.27485 0.19695" rpy="0 0 0"/><geometry><box size="0.01500 0.54969 0.38991"/></geometry></visual>
    <collision><origin xyz="0.00750 0.27485 0.19695" rpy="0 0 0"/><geometry><box size="0.01500 0.54969 0.38991"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.04017 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03756"/><inertia ixx="0.000021" ixy="0" ixz="0" iyy="0.000033" iyz="0" izz="0.000014"/></inertial>
    <visual><origin xyz="0.05297 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01991 0.01991 0.08034"/></geometry></visual>
    <collision><origin xyz="0.05297 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01991 0.01991 0.08034"/></geometry></collision>
    <visual><origin xyz="0.02151 0.00000 0.02026" rpy="0 0 0"/><geometry><box size="0.04301 0.01593 0.01593"/></geometry></visual>
    <collision><origin xyz="0.02151 0.00000 0.02026" rpy="0 0 0"/><geometry><box size="0.04301 0.01593 0.01593"/></geometry></collision>
    <visual><origin xyz="0.02151 0.00000 -0.02026" rpy="0 0 0"/><geometry><box size="0.04301 0.01593 0.01593"/></geometry></visual>
    <collision><origin xyz="0.02151 0.00000 -0.02026" rpy="0 0 0"/><geometry><box size="0.04301 0.01593 0.01593"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.17797 0.00000 0.12629" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.26856" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.02573" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="door_1_joint" type="revolute">
    <parent link="base"/><child link="door_1"/>
    <origin xyz="0.17797 -0.27685 0.19889" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="door_1"/><child link="handle_1"/>
    <origin xyz="0.01500 0.48730 0.17434" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
