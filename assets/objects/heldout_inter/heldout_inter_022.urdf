<?xml version="1.0"?>
<robot name="heldout_inter_022">
  <link name="base">
    <inertial><origin xyz="-0.04447 0.00000 0.26495" rpy="0 0 0"/><mass value="9.68882"/><inertia ixx="0.528470" ixy="0" ixz="0" iyy="0.461247" iyz="0" izz="0.403691"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45647 0.54002 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45647 0.54002 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.59492" rpy="0 0 0"/><geometry><box size="0.45647 0.54002 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.59492" rpy="0 0 0"/><geometry><box size="0.45647 0.54002 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.26251 0.30121" rpy="0 0 0"/><geometry><box size="0.45647 0.01500 0.60242"/></geometry></visual>
    <collision><origin xyz="0.00000 0.26251 0.30121" rpy="0 0 0"/><geometry><box size="0.45647 0.01500 0.60242"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.26251 0.30121" rpy="0 0 0"/><geometry><box size="0.45647 0.01500 0.60242"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.26251 0.30121" rpy="0 0 0"/><geometry><box size="0.45647 0.01500 0.60242"/></geometry></collision>
    <visual><origin xyz="-0.22073 0.00000 0.30121" rpy="0 0 0"/><geometry><box size="0.01500 0.54002 0.60242"/></geometry></visual>
    <collision><origin xyz="-0.22073 0.00000 0.30121" rpy="0 0 0"/><geometry><box size="0.01500 0.54002 0.60242"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06370" rpy="0 0 0"/><geometry><box size="0.45647 0.54002 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06370" rpy="0 0 0"/><geometry><box size="0.45647 0.54002 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.26801 0.26186" rpy="0 0 0"/><mass value="2.08935"/><inertia ixx="0.097055" ixy="0" ixz="0" iyy="0.047068" iyz="0" izz="0.050065"/></inertial>
    <visual><origin xyz="0.00750 -0.26801 0.26186" rpy="0 0 0"/><geometry><box size="0.01500 0.53602 0.51972"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.26801 0.26186" rpy="0 0 0"/><geometry><box size="0.01500 0.53602 0.51972"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01609 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03479"/><inertia ixx="0.000054" ixy="0" ixz="0" iyy="0.000056" iyz="0" izz="0.000003"/></inertial>
    <visual><origin xyz="0.01609 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03218 0.01140 0.13553"/></geometry></visual>
    <collision><origin xyz="0.01609 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03218 0.01140 0.13553"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.22823 0.27001 0.06370" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.52102 0.26186" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
