<?xml version="1.0"?>
<robot name="train_019">
  <link name="base">
    <inertial><origin xyz="-0.04460 0.00000 0.30691" rpy="0 0 0"/><mass value="9.51651"/><inertia ixx="0.543615" ixy="0" ixz="0" iyy="0.531008" iyz="0" izz="0.341565"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45541 0.47255 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45541 0.47255 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.67234" rpy="0 0 0"/><geometry><box size="0.45541 0.47255 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.67234" rpy="0 0 0"/><geometry><box size="0.45541 0.47255 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.22877 0.33992" rpy="0 0 0"/><geometry><box size="0.45541 0.01500 0.67984"/></geometry></visual>
    <collision><origin xyz="0.00000 0.22877 0.33992" rpy="0 0 0"/><geometry><box size="0.45541 0.01500 0.67984"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.22877 0.33992" rpy="0 0 0"/><geometry><box size="0.45541 0.01500 0.67984"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.22877 0.33992" rpy="0 0 0"/><geometry><box size="0.45541 0.01500 0.67984"/></geometry></collision>
    <visual><origin xyz="-0.22021 0.00000 0.33992" rpy="0 0 0"/><geometry><box size="0.01500 0.47255 0.67984"/></geometry></visual>
    <collision><origin xyz="-0.22021 0.00000 0.33992" rpy="0 0 0"/><geometry><box size="0.01500 0.47255 0.67984"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09665" rpy="0 0 0"/><geometry><box size="0.45541 0.47255 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09665" rpy="0 0 0"/><geometry><box size="0.45541 0.47255 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.23427 0.28409" rpy="0 0 0"/><mass value="1.98260"/><inertia ixx="0.088860" ixy="0" ixz="0" iyy="0.052626" iyz="0" izz="0.036308"/></inertial>
    <visual><origin xyz="0.00750 -0.23427 0.28409" rpy="0 0 0"/><geometry><box size="0.01500 0.46855 0.56418"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.23427 0.28409" rpy="0 0 0"/><geometry><box size="0.01500 0.46855 0.56418"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01625 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02479"/><inertia ixx="0.000007" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000007"/></inertial>
    <visual><origin xyz="0.01625 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01863" length="0.03249"/></geometry></visual>
    <collision><origin xyz="0.01625 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01863" length="0.03249"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.22771 0.23627 0.09665" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.40656 0.33024" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
