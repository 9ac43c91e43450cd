<?xml version="1.0"?>
<robot name="heldout_inter_013">
  <link name="base">
    <inertial><origin xyz="-0.04087 0.00000 0.22963" rpy="0 0 0"/><mass value="8.49042"/><inertia ixx="0.416400" ixy="0" ixz="0" iyy="0.305922" iyz="0" izz="0.348513"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.41014 0.56953 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.41014 0.56953 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.50647" rpy="0 0 0"/><geometry><box size="0.41014 0.56953 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.50647" rpy="0 0 0"/><geometry><box size="0.41014 0.56953 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.27726 0.25698" rpy="0 0 0"/><geometry><box size="0.41014 0.01500 0.51397"/></geometry></visual>
    <collision><origin xyz="0.00000 0.27726 0.25698" rpy="0 0 0"/><geometry><box size="0.41014 0.01500 0.51397"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.27726 0.25698" rpy="0 0 0"/><geometry><box size="0.41014 0.01500 0.51397"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.27726 0.25698" rpy="0 0 0"/><geometry><box size="0.41014 0.01500 0.51397"/></geometry></collision>
    <visual><origin xyz="-0.19757 0.00000 0.25698" rpy="0 0 0"/><geometry><box size="0.01500 0.56953 0.51397"/></geometry></visual>
    <collision><origin xyz="-0.19757 0.00000 0.25698" rpy="0 0 0"/><geometry><box size="0.01500 0.56953 0.51397"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09126" rpy="0 0 0"/><geometry><box size="0.41014 0.56953 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09126" rpy="0 0 0"/><geometry><box size="0.41014 0.56953 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.28276 0.20385" rpy="0 0 0"/><mass value="1.71230"/><inertia ixx="0.068892" ixy="0" ixz="0" iyy="0.023288" iyz="0" izz="0.045668"/></inertial>
    <visual><origin xyz="0.00750 0.28276 0.20385" rpy="0 0 0"/><geometry><box size="0.01500 0.56553 0.40371"/></geometry></visual>
    <collision><origin xyz="0.00750 0.28276 0.20385" rpy="0 0 0"/><geometry><box size="0.01500 0.56553 0.40371"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01523 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02180"/><inertia ixx="0.000021" ixy="0" ixz="0" iyy="0.000022" iyz="0" izz="0.000002"/></inertial>
    <visual><origin xyz="0.01523 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03045 0.00966 0.10589"/></geometry></visual>
    <collision><origin xyz="0.01523 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03045 0.00966 0.10589"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.20507 -0.28476 0.09126" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.55053 0.20385" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
