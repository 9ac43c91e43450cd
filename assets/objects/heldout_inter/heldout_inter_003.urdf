<?xml version="1.0"?>
<robot name="heldout_inter_003">
  <link name="base">
    <inertial><origin xyz="-0.02929 0.00000 0.21205" rpy="0 0 0"/><mass value="6.91288"/><inertia ixx="0.210530" ixy="0" ixz="0" iyy="0.204366" iyz="0" izz="0.178782"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.38707 0.40065 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.38707 0.40065 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.44520" rpy="0 0 0"/><geometry><box size="0.38707 0.40065 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.44520" rpy="0 0 0"/><geometry><box size="0.38707 0.40065 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.19283 0.22635" rpy="0 0 0"/><geometry><box size="0.38707 0.01500 0.45270"/></geometry></visual>
    <collision><origin xyz="0.00000 0.19283 0.22635" rpy="0 0 0"/><geometry><box size="0.38707 0.01500 0.45270"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.19283 0.22635" rpy="0 0 0"/><geometry><box size="0.38707 0.01500 0.45270"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.19283 0.22635" rpy="0 0 0"/><geometry><box size="0.38707 0.01500 0.45270"/></geometry></collision>
    <visual><origin xyz="-0.18603 0.00000 0.22635" rpy="0 0 0"/><geometry><box size="0.01500 0.40065 0.45270"/></geometry></visual>
    <collision><origin xyz="-0.18603 0.00000 0.22635" rpy="0 0 0"/><geometry><box size="0.01500 0.40065 0.45270"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.08506" rpy="0 0 0"/><geometry><box size="0.38707 0.40065 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.08506" rpy="0 0 0"/><geometry><box size="0.38707 0.40065 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.26138" rpy="0 0 0"/><geometry><box size="0.38707 0.40065 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.26138" rpy="0 0 0"/><geometry><box size="0.38707 0.40065 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.18257 0.00000 -0.02382" rpy="0 0 0"/><mass value="2.48935"/><inertia ixx="0.033022" ixy="0" ixz="0" iyy="0.032329" iyz="0" izz="0.055083"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36665 0.15732"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36665 0.15732"/></geometry></collision>
    <visual><origin xyz="-0.18853 0.00000 -0.06316" rpy="0 0 0"/><geometry><box size="0.34707 0.36065 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.18853 0.00000 -0.06316" rpy="0 0 0"/><geometry><box size="0.34707 0.36065 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.18853 0.17283 0.00000" rpy="0 0 0"/><geometry><box size="0.34707 0.01500 0.14132"/></geometry></visual>
    <collision><origin xyz="-0.18853 0.17283 0.00000" rpy="0 0 0"/><geometry><box size="0.34707 0.01500 0.14132"/></geometry></collision>
    <visual><origin xyz="-0.18853 -0.17283 0.00000" rpy="0 0 0"/><geometry><box size="0.34707 0.01500 0.14132"/></geometry></visual>
    <collision><origin xyz="-0.18853 -0.17283 0.00000" rpy="0 0 0"/><geometry><box size="0.34707 0.01500 0.14132"/></geometry></collision>
    <visual><origin xyz="-0.35457 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36065 0.14132"/></geometry></visual>
    <collision><origin xyz="-0.35457 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36065 0.14132"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01299 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03087"/><inertia ixx="0.000091" ixy="0" ixz="0" iyy="0.000002" iyz="0" izz="0.000093"/></inertial>
    <visual><origin xyz="0.01299 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02598 0.18836 0.00901"/></geometry></visual>
    <collision><origin xyz="0.01299 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02598 0.18836 0.00901"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.18257 0.00000 -0.02382" rpy="0 0 0"/><mass value="2.48935"/><inertia ixx="0.033022" ixy="0" ixz="0" iyy="0.032329" iyz="0" izz="0.055083"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36665 0.15732"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36665 0.15732"/></geometry></collision>
    <visual><origin xyz="-0.18853 0.00000 -0.06316" rpy="0 0 0"/><geometry><box size="0.34707 0.36065 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.18853 0.00000 -0.06316" rpy="0 0 0"/><geometry><box size="0.34707 0.36065 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.18853 0.17283 0.00000" rpy="0 0 0"/><geometry><box size="0.34707 0.01500 0.14132"/></geometry></visual>
    <collision><origin xyz="-0.18853 0.17283 0.00000" rpy="0 0 0"/><geometry><box size="0.34707 0.01500 0.14132"/></geometry></collision>
    <visual><origin xyz="-0.18853 -0.17283 0.00000" rpy="0 0 0"/><geometry><box size="0.34707 0.01500 0.14132"/></geometry></visual>
    <collision><origin xyz="-0.18853 -0.17283 0.00000" rpy="0 0 0"/><geometry><box size="0.34707 0.01500 0.14132"/></geometry></collision>
    <visual><origin xyz="-0.35457 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36065 0.14132"/></geometry></visual>
    <collision><origin xyz="-0.35457 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36065 0.14132"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01495 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03122"/><inertia ixx="0.000057" ixy="0" ixz="0" iyy="0.000003" iyz="0" izz="0.000060"/></inertial>
    <visual><origin xyz="0.01495 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02991 0.14831 0.01005"/></geometry></visual>
    <collision><origin xyz="0.01495 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02991 0.14831 0.01005"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.19353 0.00000 0.17322" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.29501" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.06066" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.19353 0.00000 0.34954" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.29501" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.06066" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
