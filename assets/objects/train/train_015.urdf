<?xml version="1.0"?>
<robot name="train_015">
  <link name="base">
    <inertial><origin xyz="-0.04391 0.00000 0.24152" rpy="0 0 0"/><mass value="9.99628"/><inertia ixx="0.575000" ixy="0" ixz="0" iyy="0.403088" iyz="0" izz="0.502442"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.44541 0.63621 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.44541 0.63621 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.52682" rpy="0 0 0"/><geometry><box size="0.44541 0.63621 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.52682" rpy="0 0 0"/><geometry><box size="0.44541 0.63621 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.31061 0.26716" rpy="0 0 0"/><geometry><box size="0.44541 0.01500 0.53432"/></geometry></visual>
    <collision><origin xyz="0.00000 0.31061 0.26716" rpy="0 0 0"/><geometry><box size="0.44541 0.01500 0.53432"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.31061 0.26716" rpy="0 0 0"/><geometry><box size="0.44541 0.01500 0.53432"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.31061 0.26716" rpy="0 0 0"/><geometry><box size="0.44541 0.01500 0.53432"/></geometry></collision>
    <visual><origin xyz="-0.21521 0.00000 0.26716" rpy="0 0 0"/><geometry><box size="0.01500 0.63621 0.53432"/></geometry></visual>
    <collision><origin xyz="-0.21521 0.00000 0.26716" rpy="0 0 0"/><geometry><box size="0.01500 0.63621 0.53432"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.11644" rpy="0 0 0"/><geometry><box size="0.44541 0.63621 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.11644" rpy="0 0 0"/><geometry><box size="0.44541 0.63621 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.31611 0.20144" rpy="0 0 0"/><mass value="1.89128"/><inertia ixx="0.088069" ixy="0" ixz="0" iyy="0.025111" iyz="0" izz="0.063029"/></inertial>
    <visual><origin xyz="0.00750 -0.31611 0.20144" rpy="0 0 0"/><geometry><box size="0.01500 0.63221 0.39887"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.31611 0.20144" rpy="0 0 0"/><geometry><box size="0.01500 0.63221 0.39887"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02074 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02837"/><inertia ixx="0.000008" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000008"/></inertial>
    <visual><origin xyz="0.02074 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01763" length="0.04148"/></geometry></visual>
    <collision><origin xyz="0.02074 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01763" length="0.04148"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.22271 0.31811 0.11644" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.57865 0.21157" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
