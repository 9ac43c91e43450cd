<?xml version="1.0"?>
<robot name="heldout_intra_011">
  <link name="base">
    <inertial><origin xyz="-0.04140 0.00000 0.21656" rpy="0 0 0"/><mass value="9.25538"/><inertia ixx="0.459467" ixy="0" ixz="0" iyy="0.343867" iyz="0" izz="0.430152"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45157 0.59481 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45157 0.59481 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.48436" rpy="0 0 0"/><geometry><box size="0.45157 0.59481 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.48436" rpy="0 0 0"/><geometry><box size="0.45157 0.59481 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.28990 0.24593" rpy="0 0 0"/><geometry><box size="0.45157 0.01500 0.49186"/></geometry></visual>
    <collision><origin xyz="0.00000 0.28990 0.24593" rpy="0 0 0"/><geometry><box size="0.45157 0.01500 0.49186"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.28990 0.24593" rpy="0 0 0"/><geometry><box size="0.45157 0.01500 0.49186"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.28990 0.24593" rpy="0 0 0"/><geometry><box size="0.45157 0.01500 0.49186"/></geometry></collision>
    <visual><origin xyz="-0.21828 0.00000 0.24593" rpy="0 0 0"/><geometry><box size="0.01500 0.59481 0.49186"/></geometry></visual>
    <collision><origin xyz="-0.21828 0.00000 0.24593" rpy="0 0 0"/><geometry><box size="0.01500 0.59481 0.49186"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.07727" rpy="0 0 0"/><geometry><box size="0.45157 0.59481 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.07727" rpy="0 0 0"/><geometry><box size="0.45157 0.59481 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.29540 0.19979" rpy="0 0 0"/><mass value="1.75286"/><inertia ixx="0.073845" ixy="0" ixz="0" iyy="0.022891" iyz="0" izz="0.051020"/></inertial>
    <visual><origin xyz="0.00750 -0.29540 0.19979" rpy="0 0 0"/><geometry><box size="0.01500 0.59081 0.39559"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.29540 0.19979" rpy="0 0 0"/><geometry><box size="0.01500 0.59081 0.39559"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01604 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01754"/><inertia ixx="0.000005" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000005"/></inertial>
    <visual><origin xyz="0.01604 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01577" length="0.03208"/></geometry></visual>
    <collision><origin xyz="0.01604 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01577" length="0.03208"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.22578 0.29740 0.07727" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.51339 0.16089" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
