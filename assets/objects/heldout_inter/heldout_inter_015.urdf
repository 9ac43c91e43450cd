<?xml version="1.0"?>
<robot name="heldout_inter_015">
  <link name="base">
    <inertial><origin xyz="-0.03847 0.00000 0.35519" rpy="0 0 0"/><mass value="13.77350"/><inertia ixx="1.020212" ixy="0" ixz="0" iyy="0.837419" iyz="0" izz="0.595707"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42411 0.58235 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42411 0.58235 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.73393" rpy="0 0 0"/><geometry><box size="0.42411 0.58235 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.73393" rpy="0 0 0"/><geometry><box size="0.42411 0.58235 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.28367 0.37072" rpy="0 0 0"/><geometry><box size="0.42411 0.01500 0.74143"/></geometry></visual>
    <collision><origin xyz="0.00000 0.28367 0.37072" rpy="0 0 0"/><geometry><box size="0.42411 0.01500 0.74143"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.28367 0.37072" rpy="0 0 0"/><geometry><box size="0.42411 0.01500 0.74143"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.28367 0.37072" rpy="0 0 0"/><geometry><box size="0.42411 0.01500 0.74143"/></geometry></collision>
    <visual><origin xyz="-0.20456 0.00000 0.37072" rpy="0 0 0"/><geometry><box size="0.01500 0.58235 0.74143"/></geometry></visual>
    <collision><origin xyz="-0.20456 0.00000 0.37072" rpy="0 0 0"/><geometry><box size="0.01500 0.58235 0.74143"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.12070" rpy="0 0 0"/><geometry><box size="0.42411 0.58235 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.12070" rpy="0 0 0"/><geometry><box size="0.42411 0.58235 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.32261" rpy="0 0 0"/><geometry><box size="0.42411 0.58235 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.32261" rpy="0 0 0"/><geometry><box size="0.42411 0.58235 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.52452" rpy="0 0 0"/><geometry><box size="0.42411 0.58235 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.52452" rpy="0 0 0"/><geometry><box size="0.42411 0.58235 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.20078 0.00000 -0.03000" rpy="0 0 0"/><mass value="3.95530"/><inertia ixx="0.110136" ixy="0" ixz="0" iyy="0.063532" iyz="0" izz="0.151613"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54835 0.18291"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54835 0.18291"/></geometry></collision>
    <visual><origin xyz="-0.20706 0.00000 -0.07596" rpy="0 0 0"/><geometry><box size="0.38411 0.54235 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.20706 0.00000 -0.07596" rpy="0 0 0"/><geometry><box size="0.38411 0.54235 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.20706 0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></visual>
    <collision><origin xyz="-0.20706 0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></collision>
    <visual><origin xyz="-0.20706 -0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></visual>
    <collision><origin xyz="-0.20706 -0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></collision>
    <visual><origin xyz="-0.39161 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54235 0.16691"/></geometry></visual>
    <collision><origin xyz="-0.39161 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54235 0.16691"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01625 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03494"/><inertia ixx="0.000078" ixy="0" ixz="0" iyy="0.000003" iyz="0" izz="0.000081"/></inertial>
    <visual><origin xyz="0.01625 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03249 0.16350 0.00940"/></geometry></visual>
    <collision><origin xyz="0.01625 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03249 0.16350 0.00940"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.20078 0.00000 -0.03000" rpy="0 0 0"/><mass value="3.95530"/><inertia ixx="0.110136" ixy="0" ixz="0" iyy="0.063532" iyz="0" izz="0.151613"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54835 0.18291"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54835 0.18291"/></geometry></collision>
    <visual><origin xyz="-0.20706 0.00000 -0.07596" rpy="0 0 0"/><geometry><box size="0.38411 0.54235 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.20706 0.00000 -0.07596" rpy="0 0 0"/><geometry><box size="0.38411 0.54235 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.20706 0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></visual>
    <collision><origin xyz="-0.20706 0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></collision>
    <visual><origin xyz="-0.20706 -0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></visual>
    <collision><origin xyz="-0.20706 -0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></collision>
    <visual><origin xyz="-0.39161 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54235 0.16691"/></geometry></visual>
    <collision><origin xyz="-0.39161 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54235 0.16691"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01290 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02463"/><inertia ixx="0.000033" ixy="0" ixz="0" iyy="0.000002" iyz="0" izz="0.000034"/></inertial>
    <visual><origin xyz="0.01290 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02580 0.12599 0.01083"/></geometry></visual>
    <collision><origin xyz="0.01290 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02580 0.12599 0.01083"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.20078 0.00000 -0.03000" rpy="0 0 0"/><mass value="3.95530"/><inertia ixx="0.110136" ixy="0" ixz="0" iyy="0.063532" iyz="0" izz="0.151613"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54835 0.18291"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54835 0.18291"/></geometry></collision>
    <visual><origin xyz="-0.20706 0.00000 -0.07596" rpy="0 0 0"/><geometry><box size="0.38411 0.54235 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.20706 0.00000 -0.07596" rpy="0 0 0"/><geometry><box size="0.38411 0.54235 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.20706 0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></visual>
    <collision><origin xyz="-0.20706 0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></collision>
    <visual><origin xyz="-0.20706 -0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></visual>
    <collision><origin xyz="-0.20706 -0.26367 0.00000" rpy="0 0 0"/><geometry><box size="0.38411 0.01500 0.16691"/></geometry></collision>
    <visual><origin xyz="-0.39161 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54235 0.16691"/></geometry></visual>
    <collision><origin xyz="-0.39161 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54235 0.16691"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.01587 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02784"/><inertia ixx="0.000039" ixy="0" ixz="0" iyy="0.000003" iyz="0" izz="0.000041"/></inertial>
    <visual><origin xyz="0.01587 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03175 0.12963 0.00966"/></geometry></visual>
    <collision><origin xyz="0.01587 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03175 0.12963 0.00966"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.21206 0.00000 0.22165" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.32650" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.07346" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.21206 0.00000 0.42356" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.32650" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.07346" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.21206 0.00000 0.62547" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.32650" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 0.07346" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
