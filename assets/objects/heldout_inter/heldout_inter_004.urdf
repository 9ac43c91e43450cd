<?xml version="1.0"?>
<robot name="heldout_inter_004">
  <link name="base">
    <inertial><origin xyz="-0.04787 0.00000 0.28597" rpy="0 0 0"/><mass value="10.92749"/><inertia ixx="0.748550" ixy="0" ixz="0" iyy="0.544103" iyz="0" izz="0.555890"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43928 0.64613 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43928 0.64613 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.62853" rpy="0 0 0"/><geometry><box size="0.43928 0.64613 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.62853" rpy="0 0 0"/><geometry><box size="0.43928 0.64613 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.31556 0.31802" rpy="0 0 0"/><geometry><box size="0.43928 0.01500 0.63603"/></geometry></visual>
    <collision><origin xyz="0.00000 0.31556 0.31802" rpy="0 0 0"/><geometry><box size="0.43928 0.01500 0.63603"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.31556 0.31802" rpy="0 0 0"/><geometry><box size="0.43928 0.01500 0.63603"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.31556 0.31802" rpy="0 0 0"/><geometry><box size="0.43928 0.01500 0.63603"/></geometry></collision>
    <visual><origin xyz="-0.21214 0.00000 0.31802" rpy="0 0 0"/><geometry><box size="0.01500 0.64613 0.63603"/></geometry></visual>
    <collision><origin xyz="-0.21214 0.00000 0.31802" rpy="0 0 0"/><geometry><box size="0.01500 0.64613 0.63603"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.11241" rpy="0 0 0"/><geometry><box size="0.43928 0.64613 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.11241" rpy="0 0 0"/><geometry><box size="0.43928 0.64613 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.32106 0.25431" rpy="0 0 0"/><mass value="2.43025"/><inertia ixx="0.135076" ixy="0" ixz="0" iyy="0.051617" iyz="0" izz="0.083551"/></inertial>
    <visual><origin xyz="0.00750 0.32106 0.25431" rpy="0 0 0"/><geometry><box size="0.01500 0.64213 0.50462"/></geometry></visual>
    <collision><origin xyz="0.00750 0.32106 0.25431" rpy="0 0 0"/><geometry><box size="0.01500 0.64213 0.50462"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01673 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04477"/><inertia ixx="0.000107" ixy="0" ixz="0" iyy="0.000111" iyz="0" izz="0.000005"/></inertial>
    <visual><origin xyz="0.01673 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03346 0.01130 0.16908"/></geometry></visual>
    <collision><origin xyz="0.01673 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03346 0.01130 0.16908"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.21964 -0.32306 0.11241" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.62713 0.25431" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
