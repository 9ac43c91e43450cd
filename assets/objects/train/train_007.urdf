<?xml version="1.0"?>
<robot name="train_007">
  <link name="base">
    <inertial><origin xyz="-0.04205 0.00000 0.22236" rpy="0 0 0"/><mass value="9.22831"/><inertia ixx="0.478795" ixy="0" ixz="0" iyy="0.348126" iyz="0" izz="0.422553"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43563 0.59974 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43563 0.59974 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.50525" rpy="0 0 0"/><geometry><box size="0.43563 0.59974 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.50525" rpy="0 0 0"/><geometry><box size="0.43563 0.59974 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.29237 0.25637" rpy="0 0 0"/><geometry><box size="0.43563 0.01500 0.51275"/></geometry></visual>
    <collision><origin xyz="0.00000 0.29237 0.25637" rpy="0 0 0"/><geometry><box size="0.43563 0.01500 0.51275"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.29237 0.25637" rpy="0 0 0"/><geometry><box size="0.43563 0.01500 0.51275"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.29237 0.25637" rpy="0 0 0"/><geometry><box size="0.43563 0.01500 0.51275"/></geometry></collision>
    <visual><origin xyz="-0.21032 0.00000 0.25637" rpy="0 0 0"/><geometry><box size="0.01500 0.59974 0.51275"/></geometry></visual>
    <collision><origin xyz="-0.21032 0.00000 0.25637" rpy="0 0 0"/><geometry><box size="0.01500 0.59974 0.51275"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.05612" rpy="0 0 0"/><geometry><box size="0.43563 0.59974 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.05612" rpy="0 0 0"/><geometry><box size="0.43563 0.59974 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.29787 0.22081" rpy="0 0 0"/><mass value="1.95536"/><inertia ixx="0.089038" ixy="0" ixz="0" iyy="0.031244" iyz="0" izz="0.057868"/></inertial>
    <visual><origin xyz="0.00750 0.29787 0.22081" rpy="0 0 0"/><geometry><box size="0.01500 0.59574 0.43763"/></geometry></visual>
    <collision><origin xyz="0.00750 0.29787 0.22081" rpy="0 0 0"/><geometry><box size="0.01500 0.59574 0.43763"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01781 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02115"/><inertia ixx="0.000006" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000006"/></inertial>
    <visual><origin xyz="0.01781 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01643" length="0.03563"/></geometry></visual>
    <collision><origin xyz="0.01781 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01643" length="0.03563"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.21782 -0.29987 0.05612" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.52340 0.17677" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
