<?xml version="1.0"?>
<robot name="heldout_intra_014">
  <link name="base">
    <inertial><origin xyz="-0.04114 0.00000 0.22324" rpy="0 0 0"/><mass value="8.99996"/><inertia ixx="0.456279" ixy="0" ixz="0" iyy="0.320094" iyz="0" izz="0.412768"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42941 0.60495 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42941 0.60495 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.48485" rpy="0 0 0"/><geometry><box size="0.42941 0.60495 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.48485" rpy="0 0 0"/><geometry><box size="0.42941 0.60495 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.29498 0.24617" rpy="0 0 0"/><geometry><box size="0.42941 0.01500 0.49235"/></geometry></visual>
    <collision><origin xyz="0.00000 0.29498 0.24617" rpy="0 0 0"/><geometry><box size="0.42941 0.01500 0.49235"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.29498 0.24617" rpy="0 0 0"/><geometry><box size="0.42941 0.01500 0.49235"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.29498 0.24617" rpy="0 0 0"/><geometry><box size="0.42941 0.01500 0.49235"/></geometry></collision>
    <visual><origin xyz="-0.20720 0.00000 0.24617" rpy="0 0 0"/><geometry><box size="0.01500 0.60495 0.49235"/></geometry></visual>
    <collision><origin xyz="-0.20720 0.00000 0.24617" rpy="0 0 0"/><geometry><box size="0.01500 0.60495 0.49235"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.11376" rpy="0 0 0"/><geometry><box size="0.42941 0.60495 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.11376" rpy="0 0 0"/><geometry><box size="0.42941 0.60495 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.30048 0.18179" rpy="0 0 0"/><mass value="1.62071"/><inertia ixx="0.066240" ixy="0" ixz="0" iyy="0.017494" iyz="0" izz="0.048807"/></inertial>
    <visual><origin xyz="0.00750 0.30048 0.18179" rpy="0 0 0"/><geometry><box size="0.01500 0.60095 0.35959"/></geometry></visual>
    <collision><origin xyz="0.00750 0.30048 0.18179" rpy="0 0 0"/><geometry><box size="0.01500 0.60095 0.35959"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03921 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04688"/><inertia ixx="0.000058" ixy="0" ixz="0" iyy="0.000069" iyz="0" izz="0.000014"/></inertial>
    <visual><origin xyz="0.04738 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01996 0.01996 0.12019"/></geometry></visual>
    <collision><origin xyz="0.04738 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01996 0.01996 0.12019"/></geometry></collision>
    <visual><origin xyz="0.01870 0.00000 0.04013" rpy="0 0 0"/><geometry><box size="0.03740 0.01597 0.01597"/></geometry></visual>
    <collision><origin xyz="0.01870 0.00000 0.04013" rpy="0 0 0"/><geometry><box size="0.03740 0.01597 0.01597"/></geometry></collision>
    <visual><origin xyz="0.01870 0.00000 -0.04013" rpy="0 0 0"/><geometry><box size="0.03740 0.01597 0.01597"/></geometry></visual>
    <collision><origin xyz="0.01870 0.00000 -0.04013" rpy="0 0 0"/><geometry><box size="0.03740 0.01597 0.01597"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.21470 -0.30248 0.11376" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.53279 0.16265" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
