<?xml version="1.0"?>
<robot name="train_001">
  <link name="base">
    <inertial><origin xyz="-0.02878 0.00000 0.11880" rpy="0 0 0"/><mass value="7.31571"/><inertia ixx="0.264113" ixy="0" ixz="0" iyy="0.168262" iyz="0" izz="0.345943"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45289 0.60195 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45289 0.60195 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.25875" rpy="0 0 0"/><geometry><box size="0.45289 0.60195 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.25875" rpy="0 0 0"/><geometry><box size="0.45289 0.60195 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.29347 0.13312" rpy="0 0 0"/><geometry><box size="0.45289 0.01500 0.26625"/></geometry></visual>
    <collision><origin xyz="0.00000 0.29347 0.13312" rpy="0 0 0"/><geometry><box size="0.45289 0.01500 0.26625"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.29347 0.13312" rpy="0 0 0"/><geometry><box size="0.45289 0.01500 0.26625"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.29347 0.13312" rpy="0 0 0"/><geometry><box size="0.45289 0.01500 0.26625"/></geometry></collision>
    <visual><origin xyz="-0.21895 0.00000 0.13312" rpy="0 0 0"/><geometry><box size="0.01500 0.60195 0.26625"/></geometry></visual>
    <collision><origin xyz="-0.21895 0.00000 0.13312" rpy="0 0 0"/><geometry><box size="0.01500 0.60195 0.26625"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06906" rpy="0 0 0"/><geometry><box size="0.45289 0.60195 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06906" rpy="0 0 0"/><geometry><box size="0.45289 0.60195 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.21507 0.00000 -0.02899" rpy="0 0 0"/><mass value="3.96724"/><inertia ixx="0.115445" ixy="0" ixz="0" iyy="0.069336" iyz="0" izz="0.167172"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56795 0.16319"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56795 0.16319"/></geometry></collision>
    <visual><origin xyz="-0.22145 0.00000 -0.06609" rpy="0 0 0"/><geometry><box size="0.41289 0.56195 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.22145 0.00000 -0.06609" rpy="0 0 0"/><geometry><box size="0.41289 0.56195 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.22145 0.27347 0.00000" rpy="0 0 0"/><geometry><box size="0.41289 0.01500 0.14719"/></geometry></visual>
    <collision><origin xyz="-0.22145 0.27347 0.00000" rpy="0 0 0"/><geometry><box size="0.41289 0.01500 0.14719"/></geometry></collision>
    <visual><origin xyz="-0.22145 -0.27347 0.00000" rpy="0 0 0"/><geometry><box size="0.41289 0.01500 0.14719"/></geometry></visual>
    <collision><origin xyz="-0.22145 -0.27347 0.00000" rpy="0 0 0"/><geometry><box size="0.41289 0.01500 0.14719"/></geometry></collision>
    <visual><origin xyz="-0.42039 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56195 0.14719"/></geometry></visual>
    <collision><origin xyz="-0.42039 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56195 0.14719"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02008 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01337"/><inertia ixx="0.000004" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.02008 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01230" length="0.04017"/></geometry></visual>
    <collision><origin xyz="0.02008 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01230" length="0.04017"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.22645 0.00000 0.16015" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.35096" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.03201" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
