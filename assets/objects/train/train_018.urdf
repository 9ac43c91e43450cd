<?xml version="1.0"?>
<robot name="train_018">
  <link name="base">
    <inertial><origin xyz="-0.04137 0.00000 0.26566" rpy="0 0 0"/><mass value="8.59166"/><inertia ixx="0.396397" ixy="0" ixz="0" iyy="0.407670" iyz="0" izz="0.294042"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.46175 0.44438 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.46175 0.44438 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.58931" rpy="0 0 0"/><geometry><box size="0.46175 0.44438 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.58931" rpy="0 0 0"/><geometry><box size="0.46175 0.44438 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.21469 0.29840" rpy="0 0 0"/><geometry><box size="0.46175 0.01500 0.59681"/></geometry></visual>
    <collision><origin xyz="0.00000 0.21469 0.29840" rpy="0 0 0"/><geometry><box size="0.46175 0.01500 0.59681"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.21469 0.29840" rpy="0 0 0"/><geometry><box size="0.46175 0.01500 0.59681"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.21469 0.29840" rpy="0 0 0"/><geometry><box size="0.46175 0.01500 0.59681"/></geometry></collision>
    <visual><origin xyz="-0.22338 0.00000 0.29840" rpy="0 0 0"/><geometry><box size="0.01500 0.44438 0.59681"/></geometry></visual>
    <collision><origin xyz="-0.22338 0.00000 0.29840" rpy="0 0 0"/><geometry><box size="0.01500 0.44438 0.59681"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06994" rpy="0 0 0"/><geometry><box size="0.46175 0.44438 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06994" rpy="0 0 0"/><geometry><box size="0.46175 0.44438 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.22019 0.25593" rpy="0 0 0"/><mass value="1.67741"/><inertia ixx="0.063163" ixy="0" ixz="0" iyy="0.036086" iyz="0" izz="0.027140"/></inertial>
    <visual><origin xyz="0.00750 -0.22019 0.25593" rpy="0 0 0"/><geometry><box size="0.01500 0.44038 0.50787"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.22019 0.25593" rpy="0 0 0"/><geometry><box size="0.01500 0.44038 0.50787"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03410 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02032"/><inertia ixx="0.000020" ixy="0" ixz="0" iyy="0.000024" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.04099 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01383 0.01383 0.10807"/></geometry></visual>
    <collision><origin xyz="0.04099 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01383 0.01383 0.10807"/></geometry></collision>
    <visual><origin xyz="0.01703 0.00000 0.04020" rpy="0 0 0"/><geometry><box size="0.03407 0.01107 0.01107"/></geometry></visual>
    <collision><origin xyz="0.01703 0.00000 0.04020" rpy="0 0 0"/><geometry><box size="0.03407 0.01107 0.01107"/></geometry></collision>
    <visual><origin xyz="0.01703 0.00000 -0.04020" rpy="0 0 0"/><geometry><box size="0.03407 0.01107 0.01107"/></geometry></visual>
    <collision><origin xyz="0.01703 0.00000 -0.04020" rpy="0 0 0"/><geometry><box size="0.03407 0.01107 0.01107"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.23088 0.22219 0.06994" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.38645 0.23272" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
