<?xml version="1.0"?>
<robot name="heldout_inter_018">
  <link name="base">
    <inertial><origin xyz="-0.03488 0.00000 0.24968" rpy="0 0 0"/><mass value="9.97621"/><inertia ixx="0.420317" ixy="0" ixz="0" iyy="0.418774" iyz="0" izz="0.378232"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47597 0.47792 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47597 0.47792 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.51897" rpy="0 0 0"/><geometry><box size="0.47597 0.47792 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.51897" rpy="0 0 0"/><geometry><box size="0.47597 0.47792 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.23146 0.26324" rpy="0 0 0"/><geometry><box size="0.47597 0.01500 0.52647"/></geometry></visual>
    <collision><origin xyz="0.00000 0.23146 0.26324" rpy="0 0 0"/><geometry><box size="0.47597 0.01500 0.52647"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.23146 0.26324" rpy="0 0 0"/><geometry><box size="0.47597 0.01500 0.52647"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.23146 0.26324" rpy="0 0 0"/><geometry><box size="0.47597 0.01500 0.52647"/></geometry></collision>
    <visual><origin xyz="-0.23049 0.00000 0.26324" rpy="0 0 0"/><geometry><box size="0.01500 0.47792 0.52647"/></geometry></visual>
    <collision><origin xyz="-0.23049 0.00000 0.26324" rpy="0 0 0"/><geometry><box size="0.01500 0.47792 0.52647"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.11445" rpy="0 0 0"/><geometry><box size="0.47597 0.47792 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.11445" rpy="0 0 0"/><geometry><box size="0.47597 0.47792 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.31296" rpy="0 0 0"/><geometry><box size="0.47597 0.47792 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.31296" rpy="0 0 0"/><geometry><box size="0.47597 0.47792 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.22701 0.00000 -0.02924" rpy="0 0 0"/><mass value="3.63594"/><inertia ixx="0.069474" ixy="0" ixz="0" iyy="0.071387" iyz="0" izz="0.121333"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.44392 0.17951"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.44392 0.17951"/></geometry></collision>
    <visual><origin xyz="-0.23299 0.00000 -0.07426" rpy="0 0 0"/><geometry><box size="0.43597 0.43792 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23299 0.00000 -0.07426" rpy="0 0 0"/><geometry><box size="0.43597 0.43792 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23299 0.21146 0.00000" rpy="0 0 0"/><geometry><box size="0.43597 0.01500 0.16351"/></geometry></visual>
    <collision><origin xyz="-0.23299 0.21146 0.00000" rpy="0 0 0"/><geometry><box size="0.43597 0.01500 0.16351"/></geometry></collision>
    <visual><origin xyz="-0.23299 -0.21146 0.00000" rpy="0 0 0"/><geometry><box size="0.43597 0.01500 0.16351"/></geometry></visual>
    <collision><origin xyz="-0.23299 -0.21146 0.00000" rpy="0 0 0"/><geometry><box size="0.43597 0.01500 0.16351"/></geometry></collision>
    <visual><origin xyz="-0.44347 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.43792 0.16351"/></geometry></visual>
    <collision><origin xyz="-0.44347 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.43792 0.16351"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01548 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04085"/><inertia ixx="0.000093" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000096"/></inertial>
    <visual><origin xyz="0.01548 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03097 0.16492 0.01143"/></geometry></visual>
    <collision><origin xyz="0.01548 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03097 0.16492 0.01143"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.22701 0.00000 -0.02924" rpy="0 0 0"/><mass value="3.63594"/><inertia ixx="0.069474" ixy="0" ixz="0" iyy="0.071387" iyz="0" izz="0.121333"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.44392 0.17951"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.44392 0.17951"/></geometry></collision>
    <visual><origin xyz="-0.23299 0.00000 -0.07426" rpy="0 0 0"/><geometry><box size="0.43597 0.43792 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23299 0.00000 -0.07426" rpy="0 0 0"/><geometry><box size="0.43597 0.43792 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23299 0.21146 0.00000" rpy="0 0 0"/><geometry><box size="0.43597 0.01500 0.16351"/></geometry></visual>
    <collision><origin xyz="-0.23299 0.21146 0.00000" rpy="0 0 0"/><geometry><box size="0.43597 0.01500 0.16351"/></geometry></collision>
    <visual><origin xyz="-0.23299 -0.21146 0.00000" rpy="0 0 0"/><geometry><box size="0.43597 0.01500 0.16351"/></geometry></visual>
    <collision><origin xyz="-0.23299 -0.21146 0.00000" rpy="0 0 0"/><geometry><box size="0.43597 0.01500 0.16351"/></geometry></collision>
    <visual><origin xyz="-0.44347 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.43792 0.16351"/></geometry></visual>
    <collision><origin xyz="-0.44347 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.43792 0.16351"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01662 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03935"/><inertia ixx="0.000092" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000095"/></inertial>
    <visual><origin xyz="0.01662 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03324 0.16689 0.01013"/></geometry></visual>
    <collision><origin xyz="0.01662 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03324 0.16689 0.01013"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.23799 0.00000 0.21370" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.37058" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.07176" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.23799 0.00000 0.41222" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.37058" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.07176" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
