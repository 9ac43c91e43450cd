<?xml version="1.0"?>
<robot name="heldout_intra_019">
  <link name="base">
    <inertial><origin xyz="-0.03904 0.00000 0.19875" rpy="0 0 0"/><mass value="8.74478"/><inertia ixx="0.371571" ixy="0" ixz="0" iyy="0.309204" iyz="0" izz="0.386048"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47126 0.55468 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47126 0.55468 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.44219" rpy="0 0 0"/><geometry><box size="0.47126 0.55468 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.44219" rpy="0 0 0"/><geometry><box size="0.47126 0.55468 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.26984 0.22484" rpy="0 0 0"/><geometry><box size="0.47126 0.01500 0.44969"/></geometry></visual>
    <collision><origin xyz="0.00000 0.26984 0.22484" rpy="0 0 0"/><geometry><box size="0.47126 0.01500 0.44969"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.26984 0.22484" rpy="0 0 0"/><geometry><box size="0.47126 0.01500 0.44969"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.26984 0.22484" rpy="0 0 0"/><geometry><box size="0.47126 0.01500 0.44969"/></geometry></collision>
    <visual><origin xyz="-0.22813 0.00000 0.22484" rpy="0 0 0"/><geometry><box size="0.01500 0.55468 0.44969"/></geometry></visual>
    <collision><origin xyz="-0.22813 0.00000 0.22484" rpy="0 0 0"/><geometry><box size="0.01500 0.55468 0.44969"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.07937" rpy="0 0 0"/><geometry><box size="0.47126 0.55468 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.07937" rpy="0 0 0"/><geometry><box size="0.47126 0.55468 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.27534 0.17766" rpy="0 0 0"/><mass value="1.45096"/><inertia ixx="0.051590" ixy="0" ixz="0" iyy="0.014950" iyz="0" izz="0.036694"/></inertial>
    <visual><origin xyz="0.00750 -0.27534 0.17766" rpy="0 0 0"/><geometry><box size="0.01500 0.55068 0.35131"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.27534 0.17766" rpy="0 0 0"/><geometry><box size="0.01500 0.55068 0.35131"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01959 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01668"/><inertia ixx="0.000004" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.01959 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01392" length="0.03917"/></geometry></visual>
    <collision><origin xyz="0.01959 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01392" length="0.03917"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.23563 0.27734 0.07937" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.49116 0.19790" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
