<?xml version="1.0"?>
<robot name="train_012">
  <link name="base">
    <inertial><origin xyz="-0.03171 0.00000 0.31013" rpy="0 0 0"/><mass value="9.28378"/><inertia ixx="0.466521" ixy="0" ixz="0" iyy="0.416392" iyz="0" izz="0.253341"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.36240 0.44286 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.36240 0.44286 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.63038" rpy="0 0 0"/><geometry><box size="0.36240 0.44286 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.63038" rpy="0 0 0"/><geometry><box size="0.36240 0.44286 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.21393 0.31894" rpy="0 0 0"/><geometry><box size="0.36240 0.01500 0.63788"/></geometry></visual>
    <collision><origin xyz="0.00000 0.21393 0.31894" rpy="0 0 0"/><geometry><box size="0.36240 0.01500 0.63788"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.21393 0.31894" rpy="0 0 0"/><geometry><box size="0.36240 0.01500 0.63788"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.21393 0.31894" rpy="0 0 0"/><geometry><box size="0.36240 0.01500 0.63788"/></geometry></collision>
    <visual><origin xyz="-0.17370 0.00000 0.31894" rpy="0 0 0"/><geometry><box size="0.01500 0.44286 0.63788"/></geometry></visual>
    <collision><origin xyz="-0.17370 0.00000 0.31894" rpy="0 0 0"/><geometry><box size="0.01500 0.44286 0.63788"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.12449" rpy="0 0 0"/><geometry><box size="0.36240 0.44286 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.12449" rpy="0 0 0"/><geometry><box size="0.36240 0.44286 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.29062" rpy="0 0 0"/><geometry><box size="0.36240 0.44286 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.29062" rpy="0 0 0"/><geometry><box size="0.36240 0.44286 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.45675" rpy="0 0 0"/><geometry><box size="0.36240 0.44286 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.45675" rpy="0 0 0"/><geometry><box size="0.36240 0.44286 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.17000 0.00000 -0.02303" rpy="0 0 0"/><mass value="2.45563"/><inertia ixx="0.038639" ixy="0" ixz="0" iyy="0.027725" iyz="0" izz="0.057505"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40886 0.14713"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40886 0.14713"/></geometry></collision>
    <visual><origin xyz="-0.17620 0.00000 -0.05806" rpy="0 0 0"/><geometry><box size="0.32240 0.40286 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17620 0.00000 -0.05806" rpy="0 0 0"/><geometry><box size="0.32240 0.40286 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17620 0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></visual>
    <collision><origin xyz="-0.17620 0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></collision>
    <visual><origin xyz="-0.17620 -0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></visual>
    <collision><origin xyz="-0.17620 -0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></collision>
    <visual><origin xyz="-0.32990 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.13113"/></geometry></visual>
    <collision><origin xyz="-0.32990 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.13113"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04045 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01763"/><inertia ixx="0.000017" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000021"/></inertial>
    <visual><origin xyz="0.05031 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01247 0.10542 0.01247"/></geometry></visual>
    <collision><origin xyz="0.05031 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01247 0.10542 0.01247"/></geometry></collision>
    <visual><origin xyz="0.02204 0.04024 0.00000" rpy="0 0 0"/><geometry><box size="0.04407 0.00998 0.00998"/></geometry></visual>
    <collision><origin xyz="0.02204 0.04024 0.00000" rpy="0 0 0"/><geometry><box size="0.04407 0.00998 0.00998"/></geometry></collision>
    <visual><origin xyz="0.02204 -0.04024 0.00000" rpy="0 0 0"/><geometry><box size="0.04407 0.00998 0.00998"/></geometry></visual>
    <collision><origin xyz="0.02204 -0.04024 0.00000" rpy="0 0 0"/><geometry><box size="0.04407 0.00998 0.00998"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.17000 0.00000 -0.02303" rpy="0 0 0"/><mass value="2.45563"/><inertia ixx="0.038639" ixy="0" ixz="0" iyy="0.027725" iyz="0" izz="0.057505"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40886 0.14713"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40886 0.14713"/></geometry></collision>
    <visual><origin xyz="-0.17620 0.00000 -0.05806" rpy="0 0 0"/><geometry><box size="0.32240 0.40286 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17620 0.00000 -0.05806" rpy="0 0 0"/><geometry><box size="0.32240 0.40286 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17620 0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></visual>
    <collision><origin xyz="-0.17620 0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></collision>
    <visual><origin xyz="-0.17620 -0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></visual>
    <collision><origin xyz="-0.17620 -0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></collision>
    <visual><origin xyz="-0.32990 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.13113"/></geometry></visual>
    <collision><origin xyz="-0.32990 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.13113"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03948 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02482"/><inertia ixx="0.000020" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000026"/></inertial>
    <visual><origin xyz="0.04969 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01532 0.09730 0.01532"/></geometry></visual>
    <collision><origin xyz="0.04969 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01532 0.09730 0.01532"/></geometry></collision>
    <visual><origin xyz="0.02102 0.03333 0.00000" rpy="0 0 0"/><geometry><box size="0.04203 0.01225 0.01225"/></geometry></visual>
    <collision><origin xyz="0.02102 0.03333 0.00000" rpy="0 0 0"/><geometry><box size="0.04203 0.01225 0.01225"/></geometry></collision>
    <visual><origin xyz="0.02102 -0.03333 0.00000" rpy="0 0 0"/><geometry><box size="0.04203 0.01225 0.01225"/></geometry></visual>
    <collision><origin xyz="0.02102 -0.03333 0.00000" rpy="0 0 0"/><geometry><box size="0.04203 0.01225 0.01225"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.17000 0.00000 -0.02303" rpy="0 0 0"/><mass value="2.45563"/><inertia ixx="0.038639" ixy="0" ixz="0" iyy="0.027725" iyz="0" izz="0.057505"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40886 0.14713"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40886 0.14713"/></geometry></collision>
    <visual><origin xyz="-0.17620 0.00000 -0.05806" rpy="0 0 0"/><geometry><box size="0.32240 0.40286 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17620 0.00000 -0.05806" rpy="0 0 0"/><geometry><box size="0.32240 0.40286 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17620 0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></visual>
    <collision><origin xyz="-0.17620 0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></collision>
    <visual><origin xyz="-0.17620 -0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></visual>
    <collision><origin xyz="-0.17620 -0.19393 0.00000" rpy="0 0 0"/><geometry><box size="0.32240 0.01500 0.13113"/></geometry></collision>
    <visual><origin xyz="-0.32990 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.13113"/></geometry></visual>
    <collision><origin xyz="-0.32990 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.13113"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.03506 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03243"/><inertia ixx="0.000048" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000054"/></inertial>
    <visual><origin xyz="0.04096 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01628 0.13281 0.01628"/></geometry></visual>
    <collision><origin xyz="0.04096 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01628 0.13281 0.01628"/></geometry></collision>
    <visual><origin xyz="0.01641 0.05013 0.00000" rpy="0 0 0"/><geometry><box size="0.03282 0.01302 0.01302"/></geometry></visual>
    <collision><origin xyz="0.01641 0.05013 0.00000" rpy="0 0 0"/><geometry><box size="0.03282 0.01302 0.01302"/></geometry></collision>
    <visual><origin xyz="0.01641 -0.05013 0.00000" rpy="0 0 0"/><geometry><box size="0.03282 0.01302 0.01302"/></geometry></visual>
    <collision><origin xyz="0.01641 -0.05013 0.00000" rpy="0 0 0"/><geometry><box size="0.03282 0.01302 0.01302"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.18120 0.00000 0.20756" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.27404" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.02526" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.18120 0.00000 0.37368" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.27404" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.02928" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.18120 0.00000 0.53981" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.27404" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 -0.02944" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
