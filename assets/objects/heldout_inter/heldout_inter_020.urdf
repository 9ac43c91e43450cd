<?xml version="1.0"?>
<robot name="heldout_inter_020">
  <link name="base">
    <inertial><origin xyz="-0.04270 0.00000 0.31538" rpy="0 0 0"/><mass value="12.08492"/><inertia ixx="0.933904" ixy="0" ixz="0" iyy="0.673543" iyz="0" izz="0.564399"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.38852 0.63991 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.38852 0.63991 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.71212" rpy="0 0 0"/><geometry><box size="0.38852 0.63991 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.71212" rpy="0 0 0"/><geometry><box size="0.38852 0.63991 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.31245 0.35981" rpy="0 0 0"/><geometry><box size="0.38852 0.01500 0.71962"/></geometry></visual>
    <collision><origin xyz="0.00000 0.31245 0.35981" rpy="0 0 0"/><geometry><box size="0.38852 0.01500 0.71962"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.31245 0.35981" rpy="0 0 0"/><geometry><box size="0.38852 0.01500 0.71962"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.31245 0.35981" rpy="0 0 0"/><geometry><box size="0.38852 0.01500 0.71962"/></geometry></collision>
    <visual><origin xyz="-0.18676 0.00000 0.35981" rpy="0 0 0"/><geometry><box size="0.01500 0.63991 0.71962"/></geometry></visual>
    <collision><origin xyz="-0.18676 0.00000 0.35981" rpy="0 0 0"/><geometry><box size="0.01500 0.63991 0.71962"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09288" rpy="0 0 0"/><geometry><box size="0.38852 0.63991 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09288" rpy="0 0 0"/><geometry><box size="0.38852 0.63991 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.26678" rpy="0 0 0"/><geometry><box size="0.38852 0.63991 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.26678" rpy="0 0 0"/><geometry><box size="0.38852 0.63991 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.18271 0.00000 -0.02681" rpy="0 0 0"/><mass value="3.62325"/><inertia ixx="0.118094" ixy="0" ixz="0" iyy="0.047146" iyz="0" izz="0.150750"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60591 0.15491"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60591 0.15491"/></geometry></collision>
    <visual><origin xyz="-0.18926 0.00000 -0.06195" rpy="0 0 0"/><geometry><box size="0.34852 0.59991 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.18926 0.00000 -0.06195" rpy="0 0 0"/><geometry><box size="0.34852 0.59991 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.18926 0.29245 0.00000" rpy="0 0 0"/><geometry><box size="0.34852 0.01500 0.13891"/></geometry></visual>
    <collision><origin xyz="-0.18926 0.29245 0.00000" rpy="0 0 0"/><geometry><box size="0.34852 0.01500 0.13891"/></geometry></collision>
    <visual><origin xyz="-0.18926 -0.29245 0.00000" rpy="0 0 0"/><geometry><box size="0.34852 0.01500 0.13891"/></geometry></visual>
    <collision><origin xyz="-0.18926 -0.29245 0.00000" rpy="0 0 0"/><geometry><box size="0.34852 0.01500 0.13891"/></geometry></collision>
    <visual><origin xyz="-0.35602 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.59991 0.13891"/></geometry></visual>
    <collision><origin xyz="-0.35602 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.59991 0.13891"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02032 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01936"/><inertia ixx="0.000005" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000005"/></inertial>
    <visual><origin xyz="0.02032 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01472" length="0.04065"/></geometry></visual>
    <collision><origin xyz="0.02032 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01472" length="0.04065"/></geometry></collision>
  </link>
  <link name="door_1">
    <inertial><origin xyz="0.00750 0.31795 0.21892" rpy="0 0 0"/><mass value="2.06912"/><inertia ixx="0.102180" ixy="0" ixz="0" iyy="0.032493" iyz="0" izz="0.069765"/></inertial>
    <visual><origin xyz="0.00750 0.31795 0.21892" rpy="0 0 0"/><geometry><box size="0.01500 0.63591 0.43384"/></geometry></visual>
    <collision><origin xyz="0.00750 0.31795 0.21892" rpy="0 0 0"/><geometry><box size="0.01500 0.63591 0.43384"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.04135 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03509"/><inertia ixx="0.000023" ixy="0" ixz="0" iyy="0.000033" iyz="0" izz="0.000013"/></inertial>
    <visual><origin xyz="0.05400 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01872 0.01872 0.08596"/></geometry></visual>
    <collision><origin xyz="0.05400 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01872 0.01872 0.08596"/></geometry></collision>
    <visual><origin xyz="0.02232 0.00000 0.02426" rpy="0 0 0"/><geometry><box size="0.04464 0.01497 0.01497"/></geometry></visual>
    <collision><origin xyz="0.02232 0.00000 0.02426" rpy="0 0 0"/><geometry><box size="0.04464 0.01497 0.01497"/></geometry></collision>
    <visual><origin xyz="0.02232 0.00000 -0.02426" rpy="0 0 0"/><geometry><box size="0.04464 0.01497 0.01497"/></geometry></visual>
    <collision><origin xyz="0.02232 0.00000 -0.02426" rpy="0 0 0"/><geometry><box size="0.04464 0.01497 0.01497"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.19426 0.00000 0.17983" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.29624" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.00530" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="door_1_joint" type="revolute">
    <parent link="base"/><child link="door_1"/>
    <origin xyz="0.19426 -0.31995 0.26678" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="door_1"/><child link="handle_1"/>
    <origin xyz="0.01500 0.56341 0.22504" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
