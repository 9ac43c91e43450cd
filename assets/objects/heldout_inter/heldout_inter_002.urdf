<?xml version="1.0"?>
<robot name="heldout_inter_002">
  <link name="base">
    <inertial><origin xyz="-0.03657 0.00000 0.29285" rpy="0 0 0"/><mass value="9.39797"/><inertia ixx="0.475796" ixy="0" ixz="0" iyy="0.493622" iyz="0" izz="0.280792"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43663 0.40974 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43663 0.40974 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.65556" rpy="0 0 0"/><geometry><box size="0.43663 0.40974 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.65556" rpy="0 0 0"/><geometry><box size="0.43663 0.40974 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.19737 0.33153" rpy="0 0 0"/><geometry><box size="0.43663 0.01500 0.66306"/></geometry></visual>
    <collision><origin xyz="0.00000 0.19737 0.33153" rpy="0 0 0"/><geometry><box size="0.43663 0.01500 0.66306"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.19737 0.33153" rpy="0 0 0"/><geometry><box size="0.43663 0.01500 0.66306"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.19737 0.33153" rpy="0 0 0"/><geometry><box size="0.43663 0.01500 0.66306"/></geometry></collision>
    <visual><origin xyz="-0.21082 0.00000 0.33153" rpy="0 0 0"/><geometry><box size="0.01500 0.40974 0.66306"/></geometry></visual>
    <collision><origin xyz="-0.21082 0.00000 0.33153" rpy="0 0 0"/><geometry><box size="0.01500 0.40974 0.66306"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.07738" rpy="0 0 0"/><geometry><box size="0.43663 0.40974 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.07738" rpy="0 0 0"/><geometry><box size="0.43663 0.40974 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.24706" rpy="0 0 0"/><geometry><box size="0.43663 0.40974 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.24706" rpy="0 0 0"/><geometry><box size="0.43663 0.40974 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.20734 0.00000 -0.02438" rpy="0 0 0"/><mass value="2.69926"/><inertia ixx="0.036864" ixy="0" ixz="0" iyy="0.043221" iyz="0" izz="0.069871"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.37574 0.15068"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.37574 0.15068"/></geometry></collision>
    <visual><origin xyz="-0.21332 0.00000 -0.05984" rpy="0 0 0"/><geometry><box size="0.39663 0.36974 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.21332 0.00000 -0.05984" rpy="0 0 0"/><geometry><box size="0.39663 0.36974 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.21332 0.17737 0.00000" rpy="0 0 0"/><geometry><box size="0.39663 0.01500 0.13468"/></geometry></visual>
    <collision><origin xyz="-0.21332 0.17737 0.00000" rpy="0 0 0"/><geometry><box size="0.39663 0.01500 0.13468"/></geometry></collision>
    <visual><origin xyz="-0.21332 -0.17737 0.00000" rpy="0 0 0"/><geometry><box size="0.39663 0.01500 0.13468"/></geometry></visual>
    <collision><origin xyz="-0.21332 -0.17737 0.00000" rpy="0 0 0"/><geometry><box size="0.39663 0.01500 0.13468"/></geometry></collision>
    <visual><origin xyz="-0.40413 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36974 0.13468"/></geometry></visual>
    <collision><origin xyz="-0.40413 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36974 0.13468"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02012 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01420"/><inertia ixx="0.000004" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.02012 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01267" length="0.04024"/></geometry></visual>
    <collision><origin xyz="0.02012 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01267" length="0.04024"/></geometry></collision>
  </link>
  <link name="door_1">
    <inertial><origin xyz="0.00750 0.20287 0.20050" rpy="0 0 0"/><mass value="1.20808"/><inertia ixx="0.032440" ixy="0" ixz="0" iyy="0.015890" iyz="0" izz="0.016596"/></inertial>
    <visual><origin xyz="0.00750 0.20287 0.20050" rpy="0 0 0"/><geometry><box size="0.01500 0.40574 0.39700"/></geometry></visual>
    <collision><origin xyz="0.00750 0.20287 0.20050" rpy="0 0 0"/><geometry><box size="0.01500 0.40574 0.39700"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03481 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02422"/><inertia ixx="0.000046" ixy="0" ixz="0" iyy="0.000050" iyz="0" izz="0.000005"/></inertial>
    <visual><origin xyz="0.03994 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01337 0.01337 0.15084"/></geometry></visual>
    <collision><origin xyz="0.03994 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01337 0.01337 0.15084"/></geometry></collision>
    <visual><origin xyz="0.01663 0.00000 0.06205" rpy="0 0 0"/><geometry><box size="0.03325 0.01070 0.01070"/></geometry></visual>
    <collision><origin xyz="0.01663 0.00000 0.06205" rpy="0 0 0"/><geometry><box size="0.03325 0.01070 0.01070"/></geometry></collision>
    <visual><origin xyz="0.01663 0.00000 -0.06205" rpy="0 0 0"/><geometry><box size="0.03325 0.01070 0.01070"/></geometry></visual>
    <collision><origin xyz="0.01663 0.00000 -0.06205" rpy="0 0 0"/><geometry><box size="0.03325 0.01070 0.01070"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.21832 0.00000 0.16222" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.33714" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.01361" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="door_1_joint" type="revolute">
    <parent link="base"/><child link="door_1"/>
    <origin xyz="0.21832 -0.20487 0.24706" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="door_1"/><child link="handle_1"/>
    <origin xyz="0.01500 0.35164 0.16350" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
