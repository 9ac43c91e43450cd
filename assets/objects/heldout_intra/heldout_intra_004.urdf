<?xml version="1.0"?>
<robot name="heldout_intra_004">
  <link name="base">
    <inertial><origin xyz="-0.03985 0.00000 0.27545" rpy="0 0 0"/><mass value="12.87726"/><inertia ixx="0.793862" ixy="0" ixz="0" iyy="0.604030" iyz="0" izz="0.683991"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47984 0.63808 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47984 0.63808 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.56924" rpy="0 0 0"/><geometry><box size="0.47984 0.63808 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.56924" rpy="0 0 0"/><geometry><box size="0.47984 0.63808 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.31154 0.28837" rpy="0 0 0"/><geometry><box size="0.47984 0.01500 0.57674"/></geometry></visual>
    <collision><origin xyz="0.00000 0.31154 0.28837" rpy="0 0 0"/><geometry><box size="0.47984 0.01500 0.57674"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.31154 0.28837" rpy="0 0 0"/><geometry><box size="0.47984 0.01500 0.57674"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.31154 0.28837" rpy="0 0 0"/><geometry><box size="0.47984 0.01500 0.57674"/></geometry></collision>
    <visual><origin xyz="-0.23242 0.00000 0.28837" rpy="0 0 0"/><geometry><box size="0.01500 0.63808 0.57674"/></geometry></visual>
    <collision><origin xyz="-0.23242 0.00000 0.28837" rpy="0 0 0"/><geometry><box size="0.01500 0.63808 0.57674"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.13685" rpy="0 0 0"/><geometry><box size="0.47984 0.63808 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.13685" rpy="0 0 0"/><geometry><box size="0.47984 0.63808 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.34930" rpy="0 0 0"/><geometry><box size="0.47984 0.63808 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.34930" rpy="0 0 0"/><geometry><box size="0.47984 0.63808 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.22864 0.00000 -0.03327" rpy="0 0 0"/><mass value="4.81609"/><inertia ixx="0.161474" ixy="0" ixz="0" iyy="0.098049" iyz="0" izz="0.229484"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60408 0.19345"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60408 0.19345"/></geometry></collision>
    <visual><origin xyz="-0.23492 0.00000 -0.08122" rpy="0 0 0"/><geometry><box size="0.43984 0.59808 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23492 0.00000 -0.08122" rpy="0 0 0"/><geometry><box size="0.43984 0.59808 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23492 0.29154 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.17745"/></geometry></visual>
    <collision><origin xyz="-0.23492 0.29154 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.17745"/></geometry></collision>
    <visual><origin xyz="-0.23492 -0.29154 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.17745"/></geometry></visual>
    <collision><origin xyz="-0.23492 -0.29154 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.17745"/></geometry></collision>
    <visual><origin xyz="-0.44734 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.59808 0.17745"/></geometry></visual>
    <collision><origin xyz="-0.44734 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.59808 0.17745"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03843 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01779"/><inertia ixx="0.000012" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000017"/></inertial>
    <visual><origin xyz="0.04878 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01327 0.09051 0.01327"/></geometry></visual>
    <collision><origin xyz="0.04878 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01327 0.09051 0.01327"/></geometry></collision>
    <visual><origin xyz="0.02107 0.03199 0.00000" rpy="0 0 0"/><geometry><box size="0.04215 0.01061 0.01061"/></geometry></visual>
    <collision><origin xyz="0.02107 0.03199 0.00000" rpy="0 0 0"/><geometry><box size="0.04215 0.01061 0.01061"/></geometry></collision>
    <visual><origin xyz="0.02107 -0.03199 0.00000" rpy="0 0 0"/><geometry><box size="0.04215 0.01061 0.01061"/></geometry></visual>
    <collision><origin xyz="0.02107 -0.03199 0.00000" rpy="0 0 0"/><geometry><box size="0.04215 0.01061 0.01061"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.22864 0.00000 -0.03327" rpy="0 0 0"/><mass value="4.81609"/><inertia ixx="0.161474" ixy="0" ixz="0" iyy="0.098049" iyz="0" izz="0.229484"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60408 0.19345"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60408 0.19345"/></geometry></collision>
    <visual><origin xyz="-0.23492 0.00000 -0.08122" rpy="0 0 0"/><geometry><box size="0.43984 0.59808 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23492 0.00000 -0.08122" rpy="0 0 0"/><geometry><box size="0.43984 0.59808 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23492 0.29154 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.17745"/></geometry></visual>
    <collision><origin xyz="-0.23492 0.29154 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.17745"/></geometry></collision>
    <visual><origin xyz="-0.23492 -0.29154 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.17745"/></geometry></visual>
    <collision><origin xyz="-0.23492 -0.29154 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.17745"/></geometry></collision>
    <visual><origin xyz="-0.44734 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.59808 0.17745"/></geometry></visual>
    <collision><origin xyz="-0.44734 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.59808 0.17745"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03313 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03204"/><inertia ixx="0.000028" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000034"/></inertial>
    <visual><origin xyz="0.04004 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01802 0.10126 0.01802"/></geometry></visual>
    <collision><origin xyz="0.04004 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01802 0.10126 0.01802"/></geometry></collision>
    <visual><origin xyz="0.01551 0.03261 0.00000" rpy="0 0 0"/><geometry><box size="0.03103 0.01441 0.01441"/></geometry></visual>
    <collision><origin xyz="0.01551 0.03261 0.00000" rpy="0 0 0"/><geometry><box size="0.03103 0.01441 0.01441"/></geometry></collision>
    <visual><origin xyz="0.01551 -0.03261 0.00000" rpy="0 0 0"/><geometry><box size="0.03103 0.01441 0.01441"/></geometry></visual>
    <collision><origin xyz="0.01551 -0.03261 0.00000" rpy="0 0 0"/><geometry><box size="0.03103 0.01441 0.01441"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.23992 0.00000 0.24307" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.37386" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.03874" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.23992 0.00000 0.45552" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.37386" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 -0.02110" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
