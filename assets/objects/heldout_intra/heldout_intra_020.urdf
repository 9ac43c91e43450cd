<?xml version="1.0"?>
<robot name="heldout_intra_020">
  <link name="base">
    <inertial><origin xyz="-0.03683 0.00000 0.36446" rpy="0 0 0"/><mass value="13.04347"/><inertia ixx="0.834811" ixy="0" ixz="0" iyy="0.892357" iyz="0" izz="0.476878"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.49582 0.43920 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.49582 0.43920 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.75088" rpy="0 0 0"/><geometry><box size="0.49582 0.43920 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.75088" rpy="0 0 0"/><geometry><box size="0.49582 0.43920 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.21210 0.37919" rpy="0 0 0"/><geometry><box size="0.49582 0.01500 0.75838"/></geometry></visual>
    <collision><origin xyz="0.00000 0.21210 0.37919" rpy="0 0 0"/><geometry><box size="0.49582 0.01500 0.75838"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.21210 0.37919" rpy="0 0 0"/><geometry><box size="0.49582 0.01500 0.75838"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.21210 0.37919" rpy="0 0 0"/><geometry><box size="0.49582 0.01500 0.75838"/></geometry></collision>
    <visual><origin xyz="-0.24041 0.00000 0.37919" rpy="0 0 0"/><geometry><box size="0.01500 0.43920 0.75838"/></geometry></visual>
    <collision><origin xyz="-0.24041 0.00000 0.37919" rpy="0 0 0"/><geometry><box size="0.01500 0.43920 0.75838"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.12356" rpy="0 0 0"/><geometry><box size="0.49582 0.43920 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.12356" rpy="0 0 0"/><geometry><box size="0.49582 0.43920 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.33017" rpy="0 0 0"/><geometry><box size="0.49582 0.43920 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.33017" rpy="0 0 0"/><geometry><box size="0.49582 0.43920 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.53677" rpy="0 0 0"/><geometry><box size="0.49582 0.43920 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.53677" rpy="0 0 0"/><geometry><box size="0.49582 0.43920 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.23712 0.00000 -0.02950" rpy="0 0 0"/><mass value="3.62191"/><inertia ixx="0.060178" ixy="0" ixz="0" iyy="0.077528" iyz="0" izz="0.116460"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40520 0.18760"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40520 0.18760"/></geometry></collision>
    <visual><origin xyz="-0.24291 0.00000 -0.07830" rpy="0 0 0"/><geometry><box size="0.45582 0.39920 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.24291 0.00000 -0.07830" rpy="0 0 0"/><geometry><box size="0.45582 0.39920 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.24291 0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></visual>
    <collision><origin xyz="-0.24291 0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></collision>
    <visual><origin xyz="-0.24291 -0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></visual>
    <collision><origin xyz="-0.24291 -0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></collision>
    <visual><origin xyz="-0.46332 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39920 0.17160"/></geometry></visual>
    <collision><origin xyz="-0.46332 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39920 0.17160"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04104 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02277"/><inertia ixx="0.000049" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000054"/></inertial>
    <visual><origin xyz="0.04779 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01236 0.15953 0.01236"/></geometry></visual>
    <collision><origin xyz="0.04779 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01236 0.15953 0.01236"/></geometry></collision>
    <visual><origin xyz="0.02081 0.06740 0.00000" rpy="0 0 0"/><geometry><box size="0.04161 0.00989 0.00989"/></geometry></visual>
    <collision><origin xyz="0.02081 0.06740 0.00000" rpy="0 0 0"/><geometry><box size="0.04161 0.00989 0.00989"/></geometry></collision>
    <visual><origin xyz="0.02081 -0.06740 0.00000" rpy="0 0 0"/><geometry><box size="0.04161 0.00989 0.00989"/></geometry></visual>
    <collision><origin xyz="0.02081 -0.06740 0.00000" rpy="0 0 0"/><geometry><box size="0.04161 0.00989 0.00989"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.23712 0.00000 -0.02950" rpy="0 0 0"/><mass value="3.62191"/><inertia ixx="0.060178" ixy="0" ixz="0" iyy="0.077528" iyz="0" izz="0.116460"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40520 0.18760"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40520 0.18760"/></geometry></collision>
    <visual><origin xyz="-0.24291 0.00000 -0.07830" rpy="0 0 0"/><geometry><box size="0.45582 0.39920 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.24291 0.00000 -0.07830" rpy="0 0 0"/><geometry><box size="0.45582 0.39920 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.24291 0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></visual>
    <collision><origin xyz="-0.24291 0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></collision>
    <visual><origin xyz="-0.24291 -0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></visual>
    <collision><origin xyz="-0.24291 -0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></collision>
    <visual><origin xyz="-0.46332 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39920 0.17160"/></geometry></visual>
    <collision><origin xyz="-0.46332 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39920 0.17160"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03290 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02596"/><inertia ixx="0.000033" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000037"/></inertial>
    <visual><origin xyz="0.03849 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01509 0.12325 0.01509"/></geometry></visual>
    <collision><origin xyz="0.03849 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01509 0.12325 0.01509"/></geometry></collision>
    <visual><origin xyz="0.01547 0.04654 0.00000" rpy="0 0 0"/><geometry><box size="0.03095 0.01207 0.01207"/></geometry></visual>
    <collision><origin xyz="0.01547 0.04654 0.00000" rpy="0 0 0"/><geometry><box size="0.03095 0.01207 0.01207"/></geometry></collision>
    <visual><origin xyz="0.01547 -0.04654 0.00000" rpy="0 0 0"/><geometry><box size="0.03095 0.01207 0.01207"/></geometry></visual>
    <collision><origin xyz="0.01547 -0.04654 0.00000" rpy="0 0 0"/><geometry><box size="0.03095 0.01207 0.01207"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.23712 0.00000 -0.02950" rpy="0 0 0"/><mass value="3.62191"/><inertia ixx="0.060178" ixy="0" ixz="0" iyy="0.077528" iyz="0" izz="0.116460"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40520 0.18760"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40520 0.18760"/></geometry></collision>
    <visual><origin xyz="-0.24291 0.00000 -0.07830" rpy="0 0 0"/><geometry><box size="0.45582 0.39920 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.24291 0.00000 -0.07830" rpy="0 0 0"/><geometry><box size="0.45582 0.39920 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.24291 0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></visual>
    <collision><origin xyz="-0.24291 0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></collision>
    <visual><origin xyz="-0.24291 -0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></visual>
    <collision><origin xyz="-0.24291 -0.19210 0.00000" rpy="0 0 0"/><geometry><box size="0.45582 0.01500 0.17160"/></geometry></collision>
    <visual><origin xyz="-0.46332 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39920 0.17160"/></geometry></visual>
    <collision><origin xyz="-0.46332 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39920 0.17160"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.03497 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02201"/><inertia ixx="0.000022" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000026"/></inertial>
    <visual><origin xyz="0.04211 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01427 0.10961 0.01427"/></geometry></visual>
    <collision><origin xyz="0.04211 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01427 0.10961 0.01427"/></geometry></collision>
    <visual><origin xyz="0.01749 0.04053 0.00000" rpy="0 0 0"/><geometry><box size="0.03497 0.01142 0.01142"/></geometry></visual>
    <collision><origin xyz="0.01749 0.04053 0.00000" rpy="0 0 0"/><geometry><box size="0.03497 0.01142 0.01142"/></geometry></collision>
    <visual><origin xyz="0.01749 -0.04053 0.00000" rpy="0 0 0"/><geometry><box size="0.03497 0.01142 0.01142"/></geometry></visual>
    <collision><origin xyz="0.01749 -0.04053 0.00000" rpy="0 0 0"/><geometry><box size="0.03497 0.01142 0.01142"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.24791 0.00000 0.22687" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.38744" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.03465" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.24791 0.00000 0.43347" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.38744" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.03958" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.24791 0.00000 0.64007" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.38744" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 -0.00126" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
