<?xml version="1.0"?>
<robot name="heldout_intra_023">
  <link name="base">
    <inertial><origin xyz="-0.04378 0.00000 0.31048" rpy="0 0 0"/><mass value="8.90476"/><inertia ixx="0.517427" ixy="0" ixz="0" iyy="0.482118" iyz="0" izz="0.291885"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.41579 0.46953 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.41579 0.46953 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.68302" rpy="0 0 0"/><geometry><box size="0.41579 0.46953 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.68302" rpy="0 0 0"/><geometry><box size="0.41579 0.46953 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.22727 0.34526" rpy="0 0 0"/><geometry><box size="0.41579 0.01500 0.69052"/></geometry></visual>
    <collision><origin xyz="0.00000 0.22727 0.34526" rpy="0 0 0"/><geometry><box size="0.41579 0.01500 0.69052"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.22727 0.34526" rpy="0 0 0"/><geometry><box size="0.41579 0.01500 0.69052"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.22727 0.34526" rpy="0 0 0"/><geometry><box size="0.41579 0.01500 0.69052"/></geometry></collision>
    <visual><origin xyz="-0.20039 0.00000 0.34526" rpy="0 0 0"/><geometry><box size="0.01500 0.46953 0.69052"/></geometry></visual>
    <collision><origin xyz="-0.20039 0.00000 0.34526" rpy="0 0 0"/><geometry><box size="0.01500 0.46953 0.69052"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.08086" rpy="0 0 0"/><geometry><box size="0.41579 0.46953 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.08086" rpy="0 0 0"/><geometry><box size="0.41579 0.46953 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.23277 0.29733" rpy="0 0 0"/><mass value="2.06230"/><inertia ixx="0.097203" ixy="0" ixz="0" iyy="0.059997" iyz="0" izz="0.037284"/></inertial>
    <visual><origin xyz="0.00750 0.23277 0.29733" rpy="0 0 0"/><geometry><box size="0.01500 0.46553 0.59066"/></geometry></visual>
    <collision><origin xyz="0.00750 0.23277 0.29733" rpy="0 0 0"/><geometry><box size="0.01500 0.46553 0.59066"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02164 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02244"/><inertia ixx="0.000006" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000006"/></inertial>
    <visual><origin xyz="0.02164 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01536" length="0.04327"/></geometry></visual>
    <collision><origin xyz="0.02164 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01536" length="0.04327"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.20789 -0.23477 0.08086" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.40742 0.33776" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
