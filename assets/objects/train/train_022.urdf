<?xml version="1.0"?>
<robot name="train_022">
  <link name="base">
    <inertial><origin xyz="-0.04384 0.00000 0.25669" rpy="0 0 0"/><mass value="9.55427"/><inertia ixx="0.524794" ixy="0" ixz="0" iyy="0.408334" iyz="0" izz="0.423067"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43880 0.58208 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43880 0.58208 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.55846" rpy="0 0 0"/><geometry><box size="0.43880 0.58208 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.55846" rpy="0 0 0"/><geometry><box size="0.43880 0.58208 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.28354 0.28298" rpy="0 0 0"/><geometry><box size="0.43880 0.01500 0.56596"/></geometry></visual>
    <collision><origin xyz="0.00000 0.28354 0.28298" rpy="0 0 0"/><geometry><box size="0.43880 0.01500 0.56596"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.28354 0.28298" rpy="0 0 0"/><geometry><box size="0.43880 0.01500 0.56596"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.28354 0.28298" rpy="0 0 0"/><geometry><box size="0.43880 0.01500 0.56596"/></geometry></collision>
    <visual><origin xyz="-0.21190 0.00000 0.28298" rpy="0 0 0"/><geometry><box size="0.01500 0.58208 0.56596"/></geometry></visual>
    <collision><origin xyz="-0.21190 0.00000 0.28298" rpy="0 0 0"/><geometry><box size="0.01500 0.58208 0.56596"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.11906" rpy="0 0 0"/><geometry><box size="0.43880 0.58208 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.11906" rpy="0 0 0"/><geometry><box size="0.43880 0.58208 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.28904 0.21595" rpy="0 0 0"/><mass value="1.85523"/><inertia ixx="0.079973" ixy="0" ixz="0" iyy="0.028343" iyz="0" izz="0.051700"/></inertial>
    <visual><origin xyz="0.00750 0.28904 0.21595" rpy="0 0 0"/><geometry><box size="0.01500 0.57808 0.42791"/></geometry></visual>
    <collision><origin xyz="0.00750 0.28904 0.21595" rpy="0 0 0"/><geometry><box size="0.01500 0.57808 0.42791"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04172 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03534"/><inertia ixx="0.000044" ixy="0" ixz="0" iyy="0.000054" iyz="0" izz="0.000011"/></inertial>
    <visual><origin xyz="0.05089 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01695 0.01695 0.12134"/></geometry></visual>
    <collision><origin xyz="0.05089 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01695 0.01695 0.12134"/></geometry></collision>
    <visual><origin xyz="0.02121 0.00000 0.04372" rpy="0 0 0"/><geometry><box size="0.04242 0.01356 0.01356"/></geometry></visual>
    <collision><origin xyz="0.02121 0.00000 0.04372" rpy="0 0 0"/><geometry><box size="0.04242 0.01356 0.01356"/></geometry></collision>
    <visual><origin xyz="0.02121 0.00000 -0.04372" rpy="0 0 0"/><geometry><box size="0.04242 0.01356 0.01356"/></geometry></visual>
    <collision><origin xyz="0.02121 0.00000 -0.04372" rpy="0 0 0"/><geometry><box size="0.04242 0.01356 0.01356"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.21940 -0.29104 0.11906" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.51730 0.25245" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
