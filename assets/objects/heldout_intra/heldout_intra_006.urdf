<?xml version="1.0"?>
<robot name="heldout_intra_006">
  <link name="base">
    <inertial><origin xyz="-0.04696 0.00000 0.26313" rpy="0 0 0"/><mass value="11.02791"/><inertia ixx="0.709713" ixy="0" ixz="0" iyy="0.519442" iyz="0" izz="0.585961"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.46399 0.64987 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.46399 0.64987 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.58406" rpy="0 0 0"/><geometry><box size="0.46399 0.64987 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.58406" rpy="0 0 0"/><geometry><box size="0.46399 0.64987 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.31743 0.29578" rpy="0 0 0"/><geometry><box size="0.46399 0.01500 0.59156"/></geometry></visual>
    <collision><origin xyz="0.00000 0.31743 0.29578" rpy="0 0 0"/><geometry><box size="0.46399 0.01500 0.59156"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.31743 0.29578" rpy="0 0 0"/><geometry><box size="0.46399 0.01500 0.59156"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.31743 0.29578" rpy="0 0 0"/><geometry><box size="0.46399 0.01500 0.59156"/></geometry></collision>
    <visual><origin xyz="-0.22449 0.00000 0.29578" rpy="0 0 0"/><geometry><box size="0.01500 0.64987 0.59156"/></geometry></visual>
    <collision><origin xyz="-0.22449 0.00000 0.29578" rpy="0 0 0"/><geometry><box size="0.01500 0.64987 0.59156"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09673" rpy="0 0 0"/><geometry><box size="0.46399 0.64987 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09673" rpy="0 0 0"/><geometry><box size="0.46399 0.64987 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.32293 0.23992" rpy="0 0 0"/><mass value="2.30494"/><inertia ixx="0.123614" ixy="0" ixz="0" iyy="0.043533" iyz="0" izz="0.080168"/></inertial>
    <visual><origin xyz="0.00750 0.32293 0.23992" rpy="0 0 0"/><geometry><box size="0.01500 0.64587 0.47583"/></geometry></visual>
    <collision><origin xyz="0.00750 0.32293 0.23992" rpy="0 0 0"/><geometry><box size="0.01500 0.64587 0.47583"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03799 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03986"/><inertia ixx="0.000069" ixy="0" ixz="0" iyy="0.000077" iyz="0" izz="0.000010"/></inertial>
    <visual><origin xyz="0.04443 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01737 0.01737 0.14295"/></geometry></visual>
    <collision><origin xyz="0.04443 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01737 0.01737 0.14295"/></geometry></collision>
    <visual><origin xyz="0.01787 0.00000 0.05411" rpy="0 0 0"/><geometry><box size="0.03575 0.01390 0.01390"/></geometry></visual>
    <collision><origin xyz="0.01787 0.00000 0.05411" rpy="0 0 0"/><geometry><box size="0.03575 0.01390 0.01390"/></geometry></collision>
    <visual><origin xyz="0.01787 0.00000 -0.05411" rpy="0 0 0"/><geometry><box size="0.03575 0.01390 0.01390"/></geometry></visual>
    <collision><origin xyz="0.01787 0.00000 -0.05411" rpy="0 0 0"/><geometry><box size="0.03575 0.01390 0.01390"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.23199 -0.32493 0.09673" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.59262 0.28439" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
