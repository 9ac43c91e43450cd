<?xml version="1.0"?>
<robot name="train_002">
  <link name="base">
    <inertial><origin xyz="-0.03706 0.00000 0.22173" rpy="0 0 0"/><mass value="7.48918"/><inertia ixx="0.258100" ixy="0" ixz="0" iyy="0.286118" iyz="0" izz="0.245422"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.46805 0.41734 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.46805 0.41734 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.48177" rpy="0 0 0"/><geometry><box size="0.46805 0.41734 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.48177" rpy="0 0 0"/><geometry><box size="0.46805 0.41734 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.20117 0.24463" rpy="0 0 0"/><geometry><box size="0.46805 0.01500 0.48927"/></geometry></visual>
    <collision><origin xyz="0.00000 0.20117 0.24463" rpy="0 0 0"/><geometry><box size="0.46805 0.01500 0.48927"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.20117 0.24463" rpy="0 0 0"/><geometry><box size="0.46805 0.01500 0.48927"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.20117 0.24463" rpy="0 0 0"/><geometry><box size="0.46805 0.01500 0.48927"/></geometry></collision>
    <visual><origin xyz="-0.22652 0.00000 0.24463" rpy="0 0 0"/><geometry><box size="0.01500 0.41734 0.48927"/></geometry></visual>
    <collision><origin xyz="-0.22652 0.00000 0.24463" rpy="0 0 0"/><geometry><box size="0.01500 0.41734 0.48927"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09825" rpy="0 0 0"/><geometry><box size="0.46805 0.41734 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09825" rpy="0 0 0"/><geometry><box size="0.46805 0.41734 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.20667 0.18801" rpy="0 0 0"/><mass value="1.15327"/><inertia ixx="0.029720" ixy="0" ixz="0" iyy="0.013322" iyz="0" izz="0.016441"/></inertial>
    <visual><origin xyz="0.00750 -0.20667 0.18801" rpy="0 0 0"/><geometry><box size="0.01500 0.41334 0.37202"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.20667 0.18801" rpy="0 0 0"/><geometry><box size="0.01500 0.41334 0.37202"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03853 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02301"/><inertia ixx="0.000014" ixy="0" ixz="0" iyy="0.000020" iyz="0" izz="0.000007"/></inertial>
    <visual><origin xyz="0.04988 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01550 0.01550 0.08297"/></geometry></visual>
    <collision><origin xyz="0.04988 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01550 0.01550 0.08297"/></geometry></collision>
    <visual><origin xyz="0.02107 0.00000 0.02599" rpy="0 0 0"/><geometry><box size="0.04213 0.01240 0.01240"/></geometry></visual>
    <collision><origin xyz="0.02107 0.00000 0.02599" rpy="0 0 0"/><geometry><box size="0.04213 0.01240 0.01240"/></geometry></collision>
    <visual><origin xyz="0.02107 0.00000 -0.02599" rpy="0 0 0"/><geometry><box size="0.04213 0.01240 0.01240"/></geometry></visual>
    <collision><origin xyz="0.02107 0.00000 -0.02599" rpy="0 0 0"/><geometry><box size="0.04213 0.01240 0.01240"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.23402 0.20867 0.09825" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.35486 0.16573" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
