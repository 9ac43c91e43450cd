<?xml version="1.0"?>
<robot name="heldout_inter_009">
  <link name="base">
    <inertial><origin xyz="-0.03440 0.00000 0.30942" rpy="0 0 0"/><mass value="11.72323"/><inertia ixx="0.640937" ixy="0" ixz="0" iyy="0.634369" iyz="0" izz="0.407698"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45310 0.46046 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45310 0.46046 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.65887" rpy="0 0 0"/><geometry><box size="0.45310 0.46046 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.65887" rpy="0 0 0"/><geometry><box size="0.45310 0.46046 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.22273 0.33318" rpy="0 0 0"/><geometry><box size="0.45310 0.01500 0.66637"/></geometry></visual>
    <collision><origin xyz="0.00000 0.22273 0.33318" rpy="0 0 0"/><geometry><box size="0.45310 0.01500 0.66637"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.22273 0.33318" rpy="0 0 0"/><geometry><box size="0.45310 0.01500 0.66637"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.22273 0.33318" rpy="0 0 0"/><geometry><box size="0.45310 0.01500 0.66637"/></geometry></collision>
    <visual><origin xyz="-0.21905 0.00000 0.33318" rpy="0 0 0"/><geometry><box size="0.01500 0.46046 0.66637"/></geometry></visual>
    <collision><origin xyz="-0.21905 0.00000 0.33318" rpy="0 0 0"/><geometry><box size="0.01500 0.46046 0.66637"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06284" rpy="0 0 0"/><geometry><box size="0.45310 0.46046 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06284" rpy="0 0 0"/><geometry><box size="0.45310 0.46046 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.25901" rpy="0 0 0"/><geometry><box size="0.45310 0.46046 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.25901" rpy="0 0 0"/><geometry><box size="0.45310 0.46046 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.45519" rpy="0 0 0"/><geometry><box size="0.45310 0.46046 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.45519" rpy="0 0 0"/><geometry><box size="0.45310 0.46046 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.21559 0.00000 -0.02820" rpy="0 0 0"/><mass value="3.37638"/><inertia ixx="0.060004" ixy="0" ixz="0" iyy="0.060398" iyz="0" izz="0.102737"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42646 0.17718"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42646 0.17718"/></geometry></collision>
    <visual><origin xyz="-0.22155 0.00000 -0.07309" rpy="0 0 0"/><geometry><box size="0.41310 0.42046 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.22155 0.00000 -0.07309" rpy="0 0 0"/><geometry><box size="0.41310 0.42046 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.22155 0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></visual>
    <collision><origin xyz="-0.22155 0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></collision>
    <visual><origin xyz="-0.22155 -0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></visual>
    <collision><origin xyz="-0.22155 -0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></collision>
    <visual><origin xyz="-0.42060 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42046 0.16118"/></geometry></visual>
    <collision><origin xyz="-0.42060 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42046 0.16118"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01491 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03860"/><inertia ixx="0.000096" ixy="0" ixz="0" iyy="0.000003" iyz="0" izz="0.000098"/></inertial>
    <visual><origin xyz="0.01491 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02983 0.17199 0.01075"/></geometry></visual>
    <collision><origin xyz="0.01491 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02983 0.17199 0.01075"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.21559 0.00000 -0.02820" rpy="0 0 0"/><mass value="3.37638"/><inertia ixx="0.060004" ixy="0" ixz="0" iyy="0.060398" iyz="0" izz="0.102737"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42646 0.17718"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42646 0.17718"/></geometry></collision>
    <visual><origin xyz="-0.22155 0.00000 -0.07309" rpy="0 0 0"/><geometry><box size="0.41310 0.42046 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.22155 0.00000 -0.07309" rpy="0 0 0"/><geometry><box size="0.41310 0.42046 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.22155 0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></visual>
    <collision><origin xyz="-0.22155 0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></collision>
    <visual><origin xyz="-0.22155 -0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></visual>
    <collision><origin xyz="-0.22155 -0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></collision>
    <visual><origin xyz="-0.42060 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42046 0.16118"/></geometry></visual>
    <collision><origin xyz="-0.42060 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42046 0.16118"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01495 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02567"/><inertia ixx="0.000031" ixy="0" ixz="0" iyy="0.000002" iyz="0" izz="0.000033"/></inertial>
    <visual><origin xyz="0.01495 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02990 0.12003 0.01022"/></geometry></visual>
    <collision><origin xyz="0.01495 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02990 0.12003 0.01022"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.21559 0.00000 -0.02820" rpy="0 0 0"/><mass value="3.37638"/><inertia ixx="0.060004" ixy="0" ixz="0" iyy="0.060398" iyz="0" izz="0.102737"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42646 0.17718"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42646 0.17718"/></geometry></collision>
    <visual><origin xyz="-0.22155 0.00000 -0.07309" rpy="0 0 0"/><geometry><box size="0.41310 0.42046 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.22155 0.00000 -0.07309" rpy="0 0 0"/><geometry><box size="0.41310 0.42046 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.22155 0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></visual>
    <collision><origin xyz="-0.22155 0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></collision>
    <visual><origin xyz="-0.22155 -0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></visual>
    <collision><origin xyz="-0.22155 -0.20273 0.00000" rpy="0 0 0"/><geometry><box size="0.41310 0.01500 0.16118"/></geometry></collision>
    <visual><origin xyz="-0.42060 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42046 0.16118"/></geometry></visual>
    <collision><origin xyz="-0.42060 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42046 0.16118"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.01262 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02131"/><inertia ixx="0.000020" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.000021"/></inertial>
    <visual><origin xyz="0.01262 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02524 0.10523 0.01146"/></geometry></visual>
    <collision><origin xyz="0.01262 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02524 0.10523 0.01146"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.22655 0.00000 0.16093" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.35114" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.07059" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.22655 0.00000 0.35710" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.35114" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.07059" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.22655 0.00000 0.55328" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.35114" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 0.07059" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
