<?xml version="1.0"?>
<robot name="heldout_inter_006">
  <link name="base">
    <inertial><origin xyz="-0.03441 0.00000 0.28763" rpy="0 0 0"/><mass value="12.92114"/><inertia ixx="0.769252" ixy="0" ixz="0" iyy="0.585892" iyz="0" izz="0.581375"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42991 0.59591 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42991 0.59591 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.59192" rpy="0 0 0"/><geometry><box size="0.42991 0.59591 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.59192" rpy="0 0 0"/><geometry><box size="0.42991 0.59591 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.29045 0.29971" rpy="0 0 0"/><geometry><box size="0.42991 0.01500 0.59942"/></geometry></visual>
    <collision><origin xyz="0.00000 0.29045 0.29971" rpy="0 0 0"/><geometry><box size="0.42991 0.01500 0.59942"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.29045 0.29971" rpy="0 0 0"/><geometry><box size="0.42991 0.01500 0.59942"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.29045 0.29971" rpy="0 0 0"/><geometry><box size="0.42991 0.01500 0.59942"/></geometry></collision>
    <visual><origin xyz="-0.20745 0.00000 0.29971" rpy="0 0 0"/><geometry><box size="0.01500 0.59591 0.59942"/></geometry></visual>
    <collision><origin xyz="-0.20745 0.00000 0.29971" rpy="0 0 0"/><geometry><box size="0.01500 0.59591 0.59942"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.10659" rpy="0 0 0"/><geometry><box size="0.42991 0.59591 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.10659" rpy="0 0 0"/><geometry><box size="0.42991 0.59591 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.26587" rpy="0 0 0"/><geometry><box size="0.42991 0.59591 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.26587" rpy="0 0 0"/><geometry><box size="0.42991 0.59591 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.42514" rpy="0 0 0"/><geometry><box size="0.42991 0.59591 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.42514" rpy="0 0 0"/><geometry><box size="0.42991 0.59591 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.20344 0.00000 -0.02566" rpy="0 0 0"/><mass value="3.46181"/><inertia ixx="0.096763" ixy="0" ixz="0" iyy="0.052974" iyz="0" izz="0.138384"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56191 0.14028"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56191 0.14028"/></geometry></collision>
    <visual><origin xyz="-0.20995 0.00000 -0.05464" rpy="0 0 0"/><geometry><box size="0.38991 0.55591 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.20995 0.00000 -0.05464" rpy="0 0 0"/><geometry><box size="0.38991 0.55591 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.20995 0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></visual>
    <collision><origin xyz="-0.20995 0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></collision>
    <visual><origin xyz="-0.20995 -0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></visual>
    <collision><origin xyz="-0.20995 -0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></collision>
    <visual><origin xyz="-0.39741 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55591 0.12428"/></geometry></visual>
    <collision><origin xyz="-0.39741 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55591 0.12428"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01294 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01868"/><inertia ixx="0.000016" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.000017"/></inertial>
    <visual><origin xyz="0.01294 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02587 0.10067 0.01025"/></geometry></visual>
    <collision><origin xyz="0.01294 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02587 0.10067 0.01025"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.20344 0.00000 -0.02566" rpy="0 0 0"/><mass value="3.46181"/><inertia ixx="0.096763" ixy="0" ixz="0" iyy="0.052974" iyz="0" izz="0.138384"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56191 0.14028"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56191 0.14028"/></geometry></collision>
    <visual><origin xyz="-0.20995 0.00000 -0.05464" rpy="0 0 0"/><geometry><box size="0.38991 0.55591 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.20995 0.00000 -0.05464" rpy="0 0 0"/><geometry><box size="0.38991 0.55591 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.20995 0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></visual>
    <collision><origin xyz="-0.20995 0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></collision>
    <visual><origin xyz="-0.20995 -0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></visual>
    <collision><origin xyz="-0.20995 -0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></collision>
    <visual><origin xyz="-0.39741 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55591 0.12428"/></geometry></visual>
    <collision><origin xyz="-0.39741 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55591 0.12428"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01649 0.00000 0.00000" rpy="0 0 0"/><mass value="0.05327"/><inertia ixx="0.000176" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000180"/></inertial>
    <visual><origin xyz="0.01649 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03297 0.19880 0.01161"/></geometry></visual>
    <collision><origin xyz="0.01649 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03297 0.19880 0.01161"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.20344 0.00000 -0.02566" rpy="0 0 0"/><mass value="3.46181"/><inertia ixx="0.096763" ixy="0" ixz="0" iyy="0.052974" iyz="0" izz="0.138384"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56191 0.14028"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56191 0.14028"/></geometry></collision>
    <visual><origin xyz="-0.20995 0.00000 -0.05464" rpy="0 0 0"/><geometry><box size="0.38991 0.55591 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.20995 0.00000 -0.05464" rpy="0 0 0"/><geometry><box size="0.38991 0.55591 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.20995 0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></visual>
    <collision><origin xyz="-0.20995 0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></collision>
    <visual><origin xyz="-0.20995 -0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></visual>
    <collision><origin xyz="-0.20995 -0.27045 0.00000" rpy="0 0 0"/><geometry><box size="0.38991 0.01500 0.12428"/></geometry></collision>
    <visual><origin xyz="-0.39741 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55591 0.12428"/></geometry></visual>
    <collision><origin xyz="-0.39741 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55591 0.12428"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.01524 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04429"/><inertia ixx="0.000121" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000124"/></inertial>
    <visual><origin xyz="0.01524 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03048 0.18098 0.01147"/></geometry></visual>
    <collision><origin xyz="0.01524 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03048 0.18098 0.01147"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.21495 0.00000 0.18623" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.33142" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.05214" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.21495 0.00000 0.34551" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.33142" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.05214" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.21495 0.00000 0.50478" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.33142" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 0.05214" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
