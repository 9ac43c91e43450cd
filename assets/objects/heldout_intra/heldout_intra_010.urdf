<?xml version="1.0"?>
<robot name="heldout_intra_010">
  <link name="base">
    <inertial><origin xyz="-0.04492 0.00000 0.30239" rpy="0 0 0"/><mass value="9.24942"/><inertia ixx="0.563558" ixy="0" ixz="0" iyy="0.483314" iyz="0" izz="0.336194"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.40747 0.51975 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.40747 0.51975 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.67148" rpy="0 0 0"/><geometry><box size="0.40747 0.51975 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.67148" rpy="0 0 0"/><geometry><box size="0.40747 0.51975 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.25237 0.33949" rpy="0 0 0"/><geometry><box size="0.40747 0.01500 0.67898"/></geometry></visual>
    <collision><origin xyz="0.00000 0.25237 0.33949" rpy="0 0 0"/><geometry><box size="0.40747 0.01500 0.67898"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.25237 0.33949" rpy="0 0 0"/><geometry><box size="0.40747 0.01500 0.67898"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.25237 0.33949" rpy="0 0 0"/><geometry><box size="0.40747 0.01500 0.67898"/></geometry></collision>
    <visual><origin xyz="-0.19624 0.00000 0.33949" rpy="0 0 0"/><geometry><box size="0.01500 0.51975 0.67898"/></geometry></visual>
    <collision><origin xyz="-0.19624 0.00000 0.33949" rpy="0 0 0"/><geometry><box size="0.01500 0.51975 0.67898"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06946" rpy="0 0 0"/><geometry><box size="0.40747 0.51975 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06946" rpy="0 0 0"/><geometry><box size="0.40747 0.51975 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.25787 0.29726" rpy="0 0 0"/><mass value="2.28420"/><inertia ixx="0.117010" ixy="0" ixz="0" iyy="0.066420" iyz="0" izz="0.050675"/></inertial>
    <visual><origin xyz="0.00750 0.25787 0.29726" rpy="0 0 0"/><geometry><box size="0.01500 0.51575 0.59052"/></geometry></visual>
    <collision><origin xyz="0.00750 0.25787 0.29726" rpy="0 0 0"/><geometry><box size="0.01500 0.51575 0.59052"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04331 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04493"/><inertia ixx="0.000088" ixy="0" ixz="0" iyy="0.000100" iyz="0" izz="0.000015"/></inertial>
    <visual><origin xyz="0.05119 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01762 0.01762 0.15240"/></geometry></visual>
    <collision><origin xyz="0.05119 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01762 0.01762 0.15240"/></geometry></collision>
    <visual><origin xyz="0.02119 0.00000 0.05858" rpy="0 0 0"/><geometry><box size="0.04238 0.01410 0.01410"/></geometry></visual>
    <collision><origin xyz="0.02119 0.00000 0.05858" rpy="0 0 0"/><geometry><box size="0.04238 0.01410 0.01410"/></geometry></collision>
    <visual><origin xyz="0.02119 0.00000 -0.05858" rpy="0 0 0"/><geometry><box size="0.04238 0.01410 0.01410"/></geometry></visual>
    <collision><origin xyz="0.02119 0.00000 -0.05858" rpy="0 0 0"/><geometry><box size="0.04238 0.01410 0.01410"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.20374 -0.25987 0.06946" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.44889 0.31337" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
