<?xml version="1.0"?>
<robot name="heldout_intra_017">
  <link name="base">
    <inertial><origin xyz="-0.03209 0.00000 0.21534" rpy="0 0 0"/><mass value="8.66750"/><inertia ixx="0.372814" ixy="0" ixz="0" iyy="0.256552" iyz="0" izz="0.325504"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.38059 0.55300 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.38059 0.55300 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.45113" rpy="0 0 0"/><geometry><box size="0.38059 0.55300 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.45113" rpy="0 0 0"/><geometry><box size="0.38059 0.55300 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.26900 0.22932" rpy="0 0 0"/><geometry><box size="0.38059 0.01500 0.45863"/></geometry></visual>
    <collision><origin xyz="0.00000 0.26900 0.22932" rpy="0 0 0"/><geometry><box size="0.38059 0.01500 0.45863"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.26900 0.22932" rpy="0 0 0"/><geometry><box size="0.38059 0.01500 0.45863"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.26900 0.22932" rpy="0 0 0"/><geometry><box size="0.38059 0.01500 0.45863"/></geometry></collision>
    <visual><origin xyz="-0.18279 0.00000 0.22932" rpy="0 0 0"/><geometry><box size="0.01500 0.55300 0.45863"/></geometry></visual>
    <collision><origin xyz="-0.18279 0.00000 0.22932" rpy="0 0 0"/><geometry><box size="0.01500 0.55300 0.45863"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09393" rpy="0 0 0"/><geometry><box size="0.38059 0.55300 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09393" rpy="0 0 0"/><geometry><box size="0.38059 0.55300 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.26878" rpy="0 0 0"/><geometry><box size="0.38059 0.55300 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.26878" rpy="0 0 0"/><geometry><box size="0.38059 0.55300 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.17890 0.00000 -0.02581" rpy="0 0 0"/><mass value="3.16960"/><inertia ixx="0.077563" ixy="0" ixz="0" iyy="0.039813" iyz="0" izz="0.104545"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51900 0.15585"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51900 0.15585"/></geometry></collision>
    <visual><origin xyz="-0.18529 0.00000 -0.06243" rpy="0 0 0"/><geometry><box size="0.34059 0.51300 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.18529 0.00000 -0.06243" rpy="0 0 0"/><geometry><box size="0.34059 0.51300 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.18529 0.24900 0.00000" rpy="0 0 0"/><geometry><box size="0.34059 0.01500 0.13985"/></geometry></visual>
    <collision><origin xyz="-0.18529 0.24900 0.00000" rpy="0 0 0"/><geometry><box size="0.34059 0.01500 0.13985"/></geometry></collision>
    <visual><origin xyz="-0.18529 -0.24900 0.00000" rpy="0 0 0"/><geometry><box size="0.34059 0.01500 0.13985"/></geometry></visual>
    <collision><origin xyz="-0.18529 -0.24900 0.00000" rpy="0 0 0"/><geometry><box size="0.34059 0.01500 0.13985"/></geometry></collision>
    <visual><origin xyz="-0.34809 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51300 0.13985"/></geometry></visual>
    <collision><origin xyz="-0.34809 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51300 0.13985"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01728 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02454"/><inertia ixx="0.000007" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000007"/></inertial>
    <visual><origin xyz="0.01728 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01797" length="0.03456"/></geometry></visual>
    <collision><origin xyz="0.01728 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01797" length="0.03456"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.17890 0.00000 -0.02581" rpy="0 0 0"/><mass value="3.16960"/><inertia ixx="0.077563" ixy="0" ixz="0" iyy="0.039813" iyz="0" izz="0.104545"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51900 0.15585"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51900 0.15585"/></geometry></collision>
    <visual><origin xyz="-0.18529 0.00000 -0.06243" rpy="0 0 0"/><geometry><box size="0.34059 0.51300 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.18529 0.00000 -0.06243" rpy="0 0 0"/><geometry><box size="0.34059 0.51300 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.18529 0.24900 0.00000" rpy="0 0 0"/><geometry><box size="0.34059 0.01500 0.13985"/></geometry></visual>
    <collision><origin xyz="-0.18529 0.24900 0.00000" rpy="0 0 0"/><geometry><box size="0.34059 0.01500 0.13985"/></geometry></collision>
    <visual><origin xyz="-0.18529 -0.24900 0.00000" rpy="0 0 0"/><geometry><box size="0.34059 0.01500 0.13985"/></geometry></visual>
    <collision><origin xyz="-0.18529 -0.24900 0.00000" rpy="0 0 0"/><geometry><box size="0.34059 0.01500 0.13985"/></geometry></collision>
    <visual><origin xyz="-0.34809 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51300 0.13985"/></geometry></visual>
    <collision><origin xyz="-0.34809 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51300 0.13985"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.02157 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03264"/><inertia ixx="0.000009" ixy="0" ixz="0" iyy="0.000009" iyz="0" izz="0.000009"/></inertial>
    <visual><origin xyz="0.02157 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01855" length="0.04315"/></geometry></visual>
    <collision><origin xyz="0.02157 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01855" length="0.04315"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.19029 0.00000 0.18136" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.28950" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.00870" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.19029 0.00000 0.35621" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.28950" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.03368" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
