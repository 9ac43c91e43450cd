<?xml version="1.0"?>
<robot name="heldout_inter_012">
  <link name="base">
    <inertial><origin xyz="-0.02647 0.00000 0.12014" rpy="0 0 0"/><mass value="6.06156"/><inertia ixx="0.136019" ixy="0" ixz="0" iyy="0.148992" iyz="0" izz="0.219637"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47984 0.45229 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47984 0.45229 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.24688" rpy="0 0 0"/><geometry><box size="0.47984 0.45229 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.24688" rpy="0 0 0"/><geometry><box size="0.47984 0.45229 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.21864 0.12719" rpy="0 0 0"/><geometry><box size="0.47984 0.01500 0.25438"/></geometry></visual>
    <collision><origin xyz="0.00000 0.21864 0.12719" rpy="0 0 0"/><geometry><box size="0.47984 0.01500 0.25438"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.21864 0.12719" rpy="0 0 0"/><geometry><box size="0.47984 0.01500 0.25438"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.21864 0.12719" rpy="0 0 0"/><geometry><box size="0.47984 0.01500 0.25438"/></geometry></collision>
    <visual><origin xyz="-0.23242 0.00000 0.12719" rpy="0 0 0"/><geometry><box size="0.01500 0.45229 0.25438"/></geometry></visual>
    <collision><origin xyz="-0.23242 0.00000 0.12719" rpy="0 0 0"/><geometry><box size="0.01500 0.45229 0.25438"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09437" rpy="0 0 0"/><geometry><box size="0.47984 0.45229 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09437" rpy="0 0 0"/><geometry><box size="0.47984 0.45229 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.22867 0.00000 -0.02290" rpy="0 0 0"/><mass value="2.82138"/><inertia ixx="0.044870" ixy="0" ixz="0" iyy="0.052374" iyz="0" izz="0.089778"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.41829 0.12601"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.41829 0.12601"/></geometry></collision>
    <visual><origin xyz="-0.23492 0.00000 -0.04751" rpy="0 0 0"/><geometry><box size="0.43984 0.41229 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23492 0.00000 -0.04751" rpy="0 0 0"/><geometry><box size="0.43984 0.41229 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23492 0.19864 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.11001"/></geometry></visual>
    <collision><origin xyz="-0.23492 0.19864 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.11001"/></geometry></collision>
    <visual><origin xyz="-0.23492 -0.19864 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.11001"/></geometry></visual>
    <collision><origin xyz="-0.23492 -0.19864 0.00000" rpy="0 0 0"/><geometry><box size="0.43984 0.01500 0.11001"/></geometry></collision>
    <visual><origin xyz="-0.44734 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.41229 0.11001"/></geometry></visual>
    <collision><origin xyz="-0.44734 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.41229 0.11001"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01598 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02848"/><inertia ixx="0.000028" ixy="0" ixz="0" iyy="0.000003" iyz="0" izz="0.000030"/></inertial>
    <visual><origin xyz="0.01598 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03196 0.10812 0.01177"/></geometry></visual>
    <collision><origin xyz="0.01598 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03196 0.10812 0.01177"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.23992 0.00000 0.16688" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.37387" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.04501" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
