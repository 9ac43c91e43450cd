<?xml version="1.0"?>
<robot name="heldout_inter_008">
  <link name="base">
    <inertial><origin xyz="-0.03863 0.00000 0.28923" rpy="0 0 0"/><mass value="9.89128"/><inertia ixx="0.597210" ixy="0" ixz="0" iyy="0.488944" iyz="0" izz="0.343249"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.37754 0.52334 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.37754 0.52334 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.66380" rpy="0 0 0"/><geometry><box size="0.37754 0.52334 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.66380" rpy="0 0 0"/><geometry><box size="0.37754 0.52334 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.25417 0.33565" rpy="0 0 0"/><geometry><box size="0.37754 0.01500 0.67130"/></geometry></visual>
    <collision><origin xyz="0.00000 0.25417 0.33565" rpy="0 0 0"/><geometry><box size="0.37754 0.01500 0.67130"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.25417 0.33565" rpy="0 0 0"/><geometry><box size="0.37754 0.01500 0.67130"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.25417 0.33565" rpy="0 0 0"/><geometry><box size="0.37754 0.01500 0.67130"/></geometry></collision>
    <visual><origin xyz="-0.18127 0.00000 0.33565" rpy="0 0 0"/><geometry><box size="0.01500 0.52334 0.67130"/></geometry></visual>
    <collision><origin xyz="-0.18127 0.00000 0.33565" rpy="0 0 0"/><geometry><box size="0.01500 0.52334 0.67130"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06773" rpy="0 0 0"/><geometry><box size="0.37754 0.52334 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06773" rpy="0 0 0"/><geometry><box size="0.37754 0.52334 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.21623" rpy="0 0 0"/><geometry><box size="0.37754 0.52334 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.21623" rpy="0 0 0"/><geometry><box size="0.37754 0.52334 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.17728 0.00000 -0.02245" rpy="0 0 0"/><mass value="2.68509"/><inertia ixx="0.057333" ixy="0" ixz="0" iyy="0.031563" iyz="0" izz="0.081390"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48934 0.12951"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48934 0.12951"/></geometry></collision>
    <visual><origin xyz="-0.18377 0.00000 -0.04925" rpy="0 0 0"/><geometry><box size="0.33754 0.48334 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.18377 0.00000 -0.04925" rpy="0 0 0"/><geometry><box size="0.33754 0.48334 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.18377 0.23417 0.00000" rpy="0 0 0"/><geometry><box size="0.33754 0.01500 0.11351"/></geometry></visual>
    <collision><origin xyz="-0.18377 0.23417 0.00000" rpy="0 0 0"/><geometry><box size="0.33754 0.01500 0.11351"/></geometry></collision>
    <visual><origin xyz="-0.18377 -0.23417 0.00000" rpy="0 0 0"/><geometry><box size="0.33754 0.01500 0.11351"/></geometry></visual>
    <collision><origin xyz="-0.18377 -0.23417 0.00000" rpy="0 0 0"/><geometry><box size="0.33754 0.01500 0.11351"/></geometry></collision>
    <visual><origin xyz="-0.34504 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48334 0.11351"/></geometry></visual>
    <collision><origin xyz="-0.34504 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48334 0.11351"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03404 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03939"/><inertia ixx="0.000061" ixy="0" ixz="0" iyy="0.000009" iyz="0" izz="0.000067"/></inertial>
    <visual><origin xyz="0.03948 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01799 0.13481 0.01799"/></geometry></visual>
    <collision><origin xyz="0.03948 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01799 0.13481 0.01799"/></geometry></collision>
    <visual><origin xyz="0.01524 0.04941 0.00000" rpy="0 0 0"/><geometry><box size="0.03049 0.01439 0.01439"/></geometry></visual>
    <collision><origin xyz="0.01524 0.04941 0.00000" rpy="0 0 0"/><geometry><box size="0.03049 0.01439 0.01439"/></geometry></collision>
    <visual><origin xyz="0.01524 -0.04941 0.00000" rpy="0 0 0"/><geometry><box size="0.03049 0.01439 0.01439"/></geometry></visual>
    <collision><origin xyz="0.01524 -0.04941 0.00000" rpy="0 0 0"/><geometry><box size="0.03049 0.01439 0.01439"/></geometry></collision>
  </link>
  <link name="door_1">
    <inertial><origin xyz="0.00750 -0.25967 0.22003" rpy="0 0 0"/><mass value="1.69850"/><inertia ixx="0.065090" ixy="0" ixz="0" iyy="0.026946" iyz="0" izz="0.038208"/></inertial>
    <visual><origin xyz="0.00750 -0.25967 0.22003" rpy="0 0 0"/><geometry><box size="0.01500 0.51934 0.43606"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.25967 0.22003" rpy="0 0 0"/><geometry><box size="0.01500 0.51934 0.43606"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03644 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03689"/><inertia ixx="0.000063" ixy="0" ixz="0" iyy="0.000070" iyz="0" izz="0.000009"/></inertial>
    <visual><origin xyz="0.04240 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01687 0.01687 0.14174"/></geometry></visual>
    <collision><origin xyz="0.04240 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01687 0.01687 0.14174"/></geometry></collision>
    <visual><origin xyz="0.01698 0.00000 0.05400" rpy="0 0 0"/><geometry><box size="0.03397 0.01350 0.01350"/></geometry></visual>
    <collision><origin xyz="0.01698 0.00000 0.05400" rpy="0 0 0"/><geometry><box size="0.03397 0.01350 0.01350"/></geometry></collision>
    <visual><origin xyz="0.01698 0.00000 -0.05400" rpy="0 0 0"/><geometry><box size="0.03397 0.01350 0.01350"/></geometry></visual>
    <collision><origin xyz="0.01698 0.00000 -0.05400" rpy="0 0 0"/><geometry><box size="0.03397 0.01350 0.01350"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.18877 0.00000 0.14198" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.28691" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.01754" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="door_1_joint" type="revolute">
    <parent link="base"/><child link="door_1"/>
    <origin xyz="0.18877 0.26167 0.21623" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="door_1"/><child link="handle_1"/>
    <origin xyz="0.01500 -0.44418 0.19221" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
