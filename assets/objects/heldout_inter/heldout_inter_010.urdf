<?xml version="1.0"?>
<robot name="heldout_inter_010">
  <link name="base">
    <inertial><origin xyz="-0.04991 0.00000 0.31388" rpy="0 0 0"/><mass value="11.78872"/><inertia ixx="0.825232" ixy="0" ixz="0" iyy="0.722314" iyz="0" izz="0.574017"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.48966 0.58697 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.48966 0.58697 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.69641" rpy="0 0 0"/><geometry><box size="0.48966 0.58697 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.69641" rpy="0 0 0"/><geometry><box size="0.48966 0.58697 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.28598 0.35195" rpy="0 0 0"/><geometry><box size="0.48966 0.01500 0.70391"/></geometry></visual>
    <collision><origin xyz="0.00000 0.28598 0.35195" rpy="0 0 0"/><geometry><box size="0.48966 0.01500 0.70391"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.28598 0.35195" rpy="0 0 0"/><geometry><box size="0.48966 0.01500 0.70391"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.28598 0.35195" rpy="0 0 0"/><geometry><box size="0.48966 0.01500 0.70391"/></geometry></collision>
    <visual><origin xyz="-0.23733 0.00000 0.35195" rpy="0 0 0"/><geometry><box size="0.01500 0.58697 0.70391"/></geometry></visual>
    <collision><origin xyz="-0.23733 0.00000 0.35195" rpy="0 0 0"/><geometry><box size="0.01500 0.58697 0.70391"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09165" rpy="0 0 0"/><geometry><box size="0.48966 0.58697 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09165" rpy="0 0 0"/><geometry><box size="0.48966 0.58697 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.29148 0.29863" rpy="0 0 0"/><mass value="2.59388"/><inertia ixx="0.149538" ixy="0" ixz="0" iyy="0.076125" iyz="0" izz="0.073510"/></inertial>
    <visual><origin xyz="0.00750 0.29148 0.29863" rpy="0 0 0"/><geometry><box size="0.01500 0.58297 0.59326"/></geometry></visual>
    <collision><origin xyz="0.00750 0.29148 0.29863" rpy="0 0 0"/><geometry><box size="0.01500 0.58297 0.59326"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01675 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03540"/><inertia ixx="0.000092" ixy="0" ixz="0" iyy="0.000095" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.01675 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03350 0.00857 0.17609"/></geometry></visual>
    <collision><origin xyz="0.01675 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03350 0.00857 0.17609"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.24483 -0.29348 0.09165" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.56797 0.29863" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
