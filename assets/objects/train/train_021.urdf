<?xml version="1.0"?>
<robot name="train_021">
  <link name="base">
    <inertial><origin xyz="-0.02737 0.00000 0.11308" rpy="0 0 0"/><mass value="6.88843"/><inertia ixx="0.257176" ixy="0" ixz="0" iyy="0.137212" iyz="0" izz="0.322792"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42032 0.62101 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42032 0.62101 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.24222" rpy="0 0 0"/><geometry><box size="0.42032 0.62101 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.24222" rpy="0 0 0"/><geometry><box size="0.42032 0.62101 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.30300 0.12486" rpy="0 0 0"/><geometry><box size="0.42032 0.01500 0.24972"/></geometry></visual>
    <collision><origin xyz="0.00000 0.30300 0.12486" rpy="0 0 0"/><geometry><box size="0.42032 0.01500 0.24972"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.30300 0.12486" rpy="0 0 0"/><geometry><box size="0.42032 0.01500 0.24972"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.30300 0.12486" rpy="0 0 0"/><geometry><box size="0.42032 0.01500 0.24972"/></geometry></collision>
    <visual><origin xyz="-0.20266 0.00000 0.12486" rpy="0 0 0"/><geometry><box size="0.01500 0.62101 0.24972"/></geometry></visual>
    <collision><origin xyz="-0.20266 0.00000 0.12486" rpy="0 0 0"/><geometry><box size="0.01500 0.62101 0.24972"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.07305" rpy="0 0 0"/><geometry><box size="0.42032 0.62101 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.07305" rpy="0 0 0"/><geometry><box size="0.42032 0.62101 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.19861 0.00000 -0.02599" rpy="0 0 0"/><mass value="3.55998"/><inertia ixx="0.108263" ixy="0" ixz="0" iyy="0.052401" iyz="0" izz="0.148587"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58701 0.14267"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58701 0.14267"/></geometry></collision>
    <visual><origin xyz="-0.20516 0.00000 -0.05584" rpy="0 0 0"/><geometry><box size="0.38032 0.58101 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.20516 0.00000 -0.05584" rpy="0 0 0"/><geometry><box size="0.38032 0.58101 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.20516 0.28300 0.00000" rpy="0 0 0"/><geometry><box size="0.38032 0.01500 0.12667"/></geometry></visual>
    <collision><origin xyz="-0.20516 0.28300 0.00000" rpy="0 0 0"/><geometry><box size="0.38032 0.01500 0.12667"/></geometry></collision>
    <visual><origin xyz="-0.20516 -0.28300 0.00000" rpy="0 0 0"/><geometry><box size="0.38032 0.01500 0.12667"/></geometry></visual>
    <collision><origin xyz="-0.20516 -0.28300 0.00000" rpy="0 0 0"/><geometry><box size="0.38032 0.01500 0.12667"/></geometry></collision>
    <visual><origin xyz="-0.38782 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58101 0.12667"/></geometry></visual>
    <collision><origin xyz="-0.38782 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58101 0.12667"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01662 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02114"/><inertia ixx="0.000006" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000006"/></inertial>
    <visual><origin xyz="0.01662 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01701" length="0.03324"/></geometry></visual>
    <collision><origin xyz="0.01662 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01701" length="0.03324"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.21016 0.00000 0.15389" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.32327" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.03105" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
