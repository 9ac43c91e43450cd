<?xml version="1.0"?>
<robot name="train_003">
  <link name="base">
    <inertial><origin xyz="-0.04289 0.00000 0.28578" rpy="0 0 0"/><mass value="8.69751"/><inertia ixx="0.461516" ixy="0" ixz="0" iyy="0.416122" iyz="0" izz="0.299516"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.41870 0.48779 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.41870 0.48779 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.62402" rpy="0 0 0"/><geometry><box size="0.41870 0.48779 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.62402" rpy="0 0 0"/><geometry><box size="0.41870 0.48779 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.23639 0.31576" rpy="0 0 0"/><geometry><box size="0.41870 0.01500 0.63152"/></geometry></visual>
    <collision><origin xyz="0.00000 0.23639 0.31576" rpy="0 0 0"/><geometry><box size="0.41870 0.01500 0.63152"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.23639 0.31576" rpy="0 0 0"/><geometry><box size="0.41870 0.01500 0.63152"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.23639 0.31576" rpy="0 0 0"/><geometry><box size="0.41870 0.01500 0.63152"/></geometry></collision>
    <visual><origin xyz="-0.20185 0.00000 0.31576" rpy="0 0 0"/><geometry><box size="0.01500 0.48779 0.63152"/></geometry></visual>
    <collision><origin xyz="-0.20185 0.00000 0.31576" rpy="0 0 0"/><geometry><box size="0.01500 0.48779 0.63152"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.10300" rpy="0 0 0"/><geometry><box size="0.41870 0.48779 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.10300" rpy="0 0 0"/><geometry><box size="0.41870 0.48779 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.24189 0.25676" rpy="0 0 0"/><mass value="1.84876"/><inertia ixx="0.076056" ixy="0" ixz="0" iyy="0.040032" iyz="0" izz="0.036093"/></inertial>
    <visual><origin xyz="0.00750 -0.24189 0.25676" rpy="0 0 0"/><geometry><box size="0.01500 0.48379 0.50952"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.24189 0.25676" rpy="0 0 0"/><geometry><box size="0.01500 0.48379 0.50952"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01711 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02022"/><inertia ixx="0.000005" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000005"/></inertial>
    <visual><origin xyz="0.01711 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01639" length="0.03423"/></geometry></visual>
    <collision><origin xyz="0.01711 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01639" length="0.03423"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.20935 0.24389 0.10300" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.41475 0.30490" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
