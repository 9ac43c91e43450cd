<?xml version="1.0"?>
<robot name="train_006">
  <link name="base">
    <inertial><origin xyz="-0.04010 0.00000 0.26693" rpy="0 0 0"/><mass value="8.02596"/><inertia ixx="0.358567" ixy="0" ixz="0" iyy="0.375240" iyz="0" izz="0.246659"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.44369 0.41465 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.44369 0.41465 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.59597" rpy="0 0 0"/><geometry><box size="0.44369 0.41465 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.59597" rpy="0 0 0"/><geometry><box size="0.44369 0.41465 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.19982 0.30174" rpy="0 0 0"/><geometry><box size="0.44369 0.01500 0.60347"/></geometry></visual>
    <collision><origin xyz="0.00000 0.19982 0.30174" rpy="0 0 0"/><geometry><box size="0.44369 0.01500 0.60347"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.19982 0.30174" rpy="0 0 0"/><geometry><box size="0.44369 0.01500 0.60347"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.19982 0.30174" rpy="0 0 0"/><geometry><box size="0.44369 0.01500 0.60347"/></geometry></collision>
    <visual><origin xyz="-0.21434 0.00000 0.30174" rpy="0 0 0"/><geometry><box size="0.01500 0.41465 0.60347"/></geometry></visual>
    <collision><origin xyz="-0.21434 0.00000 0.30174" rpy="0 0 0"/><geometry><box size="0.01500 0.41465 0.60347"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.04870" rpy="0 0 0"/><geometry><box size="0.44369 0.41465 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.04870" rpy="0 0 0"/><geometry><box size="0.44369 0.41465 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.20532 0.26989" rpy="0 0 0"/><mass value="1.65011"/><inertia ixx="0.062661" ixy="0" ixz="0" iyy="0.039504" iyz="0" izz="0.023219"/></inertial>
    <visual><origin xyz="0.00750 0.20532 0.26989" rpy="0 0 0"/><geometry><box size="0.01500 0.41065 0.53578"/></geometry></visual>
    <collision><origin xyz="0.00750 0.20532 0.26989" rpy="0 0 0"/><geometry><box size="0.01500 0.41065 0.53578"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03701 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01820"/><inertia ixx="0.000010" ixy="0" ixz="0" iyy="0.000014" iyz="0" izz="0.000005"/></inertial>
    <visual><origin xyz="0.04777 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01399 0.01399 0.08060"/></geometry></visual>
    <collision><origin xyz="0.04777 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01399 0.01399 0.08060"/></geometry></collision>
    <visual><origin xyz="0.02039 0.00000 0.02631" rpy="0 0 0"/><geometry><box size="0.04078 0.01119 0.01119"/></geometry></visual>
    <collision><origin xyz="0.02039 0.00000 0.02631" rpy="0 0 0"/><geometry><box size="0.04078 0.01119 0.01119"/></geometry></collision>
    <visual><origin xyz="0.02039 0.00000 -0.02631" rpy="0 0 0"/><geometry><box size="0.04078 0.01119 0.01119"/></geometry></visual>
    <collision><origin xyz="0.02039 0.00000 -0.02631" rpy="0 0 0"/><geometry><box size="0.04078 0.01119 0.01119"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.22184 -0.20732 0.04870" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.34905 0.28231" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
