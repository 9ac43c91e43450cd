<?xml version="1.0"?>
<robot name="heldout_inter_005">
  <link name="base">
    <inertial><origin xyz="-0.04270 0.00000 0.30718" rpy="0 0 0"/><mass value="12.61075"/><inertia ixx="0.870935" ixy="0" ixz="0" iyy="0.749148" iyz="0" izz="0.563416"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45839 0.57097 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45839 0.57097 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.70155" rpy="0 0 0"/><geometry><box size="0.45839 0.57097 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.70155" rpy="0 0 0"/><geometry><box size="0.45839 0.57097 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.27799 0.35452" rpy="0 0 0"/><geometry><box size="0.45839 0.01500 0.70905"/></geometry></visual>
    <collision><origin xyz="0.00000 0.27799 0.35452" rpy="0 0 0"/><geometry><box size="0.45839 0.01500 0.70905"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.27799 0.35452" rpy="0 0 0"/><geometry><box size="0.45839 0.01500 0.70905"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.27799 0.35452" rpy="0 0 0"/><geometry><box size="0.45839 0.01500 0.70905"/></geometry></collision>
    <visual><origin xyz="-0.22169 0.00000 0.35452" rpy="0 0 0"/><geometry><box size="0.01500 0.57097 0.70905"/></geometry></visual>
    <collision><origin xyz="-0.22169 0.00000 0.35452" rpy="0 0 0"/><geometry><box size="0.01500 0.57097 0.70905"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.07228" rpy="0 0 0"/><geometry><box size="0.45839 0.57097 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.07228" rpy="0 0 0"/><geometry><box size="0.45839 0.57097 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.25660" rpy="0 0 0"/><geometry><box size="0.45839 0.57097 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.25660" rpy="0 0 0"/><geometry><box size="0.45839 0.57097 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.21789 0.00000 -0.02896" rpy="0 0 0"/><mass value="3.86367"/><inertia ixx="0.101637" ixy="0" ixz="0" iyy="0.069274" iyz="0" izz="0.153312"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53697 0.16532"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53697 0.16532"/></geometry></collision>
    <visual><origin xyz="-0.22419 0.00000 -0.06716" rpy="0 0 0"/><geometry><box size="0.41839 0.53097 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.22419 0.00000 -0.06716" rpy="0 0 0"/><geometry><box size="0.41839 0.53097 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.22419 0.25799 0.00000" rpy="0 0 0"/><geometry><box size="0.41839 0.01500 0.14932"/></geometry></visual>
    <collision><origin xyz="-0.22419 0.25799 0.00000" rpy="0 0 0"/><geometry><box size="0.41839 0.01500 0.14932"/></geometry></collision>
    <visual><origin xyz="-0.22419 -0.25799 0.00000" rpy="0 0 0"/><geometry><box size="0.41839 0.01500 0.14932"/></geometry></visual>
    <collision><origin xyz="-0.22419 -0.25799 0.00000" rpy="0 0 0"/><geometry><box size="0.41839 0.01500 0.14932"/></geometry></collision>
    <visual><origin xyz="-0.42589 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53097 0.14932"/></geometry></visual>
    <collision><origin xyz="-0.42589 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53097 0.14932"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03527 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03124"/><inertia ixx="0.000059" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000064"/></inertial>
    <visual><origin xyz="0.04057 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01526 0.14957 0.01526"/></geometry></visual>
    <collision><origin xyz="0.04057 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01526 0.14957 0.01526"/></geometry></collision>
    <visual><origin xyz="0.01647 0.05953 0.00000" rpy="0 0 0"/><geometry><box size="0.03294 0.01221 0.01221"/></geometry></visual>
    <collision><origin xyz="0.01647 0.05953 0.00000" rpy="0 0 0"/><geometry><box size="0.03294 0.01221 0.01221"/></geometry></collision>
    <visual><origin xyz="0.01647 -0.05953 0.00000" rpy="0 0 0"/><geometry><box size="0.03294 0.01221 0.01221"/></geometry></visual>
    <collision><origin xyz="0.01647 -0.05953 0.00000" rpy="0 0 0"/><geometry><box size="0.03294 0.01221 0.01221"/></geometry></collision>
  </link>
  <link name="door_1">
    <inertial><origin xyz="0.00750 0.28349 0.21872" rpy="0 0 0"/><mass value="1.84315"/><inertia ixx="0.078232" ixy="0" ixz="0" iyy="0.028892" iyz="0" izz="0.049409"/></inertial>
    <visual><origin xyz="0.00750 0.28349 0.21872" rpy="0 0 0"/><geometry><box size="0.01500 0.56697 0.43345"/></geometry></visual>
    <collision><origin xyz="0.00750 0.28349 0.21872" rpy="0 0 0"/><geometry><box size="0.01500 0.56697 0.43345"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.04091 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02366"/><inertia ixx="0.000027" ixy="0" ixz="0" iyy="0.000033" iyz="0" izz="0.000007"/></inertial>
    <visual><origin xyz="0.05017 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01408 0.01408 0.11533"/></geometry></visual>
    <collision><origin xyz="0.05017 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01408 0.01408 0.11533"/></geometry></collision>
    <visual><origin xyz="0.02157 0.00000 0.04359" rpy="0 0 0"/><geometry><box size="0.04313 0.01126 0.01126"/></geometry></visual>
    <collision><origin xyz="0.02157 0.00000 0.04359" rpy="0 0 0"/><geometry><box size="0.04313 0.01126 0.01126"/></geometry></collision>
    <visual><origin xyz="0.02157 0.00000 -0.04359" rpy="0 0 0"/><geometry><box size="0.04313 0.01126 0.01126"/></geometry></visual>
    <collision><origin xyz="0.02157 0.00000 -0.04359" rpy="0 0 0"/><geometry><box size="0.04313 0.01126 0.01126"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.22919 0.00000 0.16444" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.35563" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.03105" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="door_1_joint" type="revolute">
    <parent link="base"/><child link="door_1"/>
    <origin xyz="0.22919 -0.28549 0.25660" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="door_1"/><child link="handle_1"/>
    <origin xyz="0.01500 0.50759 0.23630" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
