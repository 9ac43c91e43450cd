<?xml version="1.0"?>
<robot name="heldout_intra_008">
  <link name="base">
    <inertial><origin xyz="-0.03093 0.00000 0.21968" rpy="0 0 0"/><mass value="7.26065"/><inertia ixx="0.268096" ixy="0" ixz="0" iyy="0.216461" iyz="0" izz="0.202674"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35329 0.45843 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35329 0.45843 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.47514" rpy="0 0 0"/><geometry><box size="0.35329 0.45843 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.47514" rpy="0 0 0"/><geometry><box size="0.35329 0.45843 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.22171 0.24132" rpy="0 0 0"/><geometry><box size="0.35329 0.01500 0.48264"/></geometry></visual>
    <collision><origin xyz="0.00000 0.22171 0.24132" rpy="0 0 0"/><geometry><box size="0.35329 0.01500 0.48264"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.22171 0.24132" rpy="0 0 0"/><geometry><box size="0.35329 0.01500 0.48264"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.22171 0.24132" rpy="0 0 0"/><geometry><box size="0.35329 0.01500 0.48264"/></geometry></collision>
    <visual><origin xyz="-0.16915 0.00000 0.24132" rpy="0 0 0"/><geometry><box size="0.01500 0.45843 0.48264"/></geometry></visual>
    <collision><origin xyz="-0.16915 0.00000 0.24132" rpy="0 0 0"/><geometry><box size="0.01500 0.45843 0.48264"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.05808" rpy="0 0 0"/><geometry><box size="0.35329 0.45843 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.05808" rpy="0 0 0"/><geometry><box size="0.35329 0.45843 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.26286" rpy="0 0 0"/><geometry><box size="0.35329 0.45843 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.26286" rpy="0 0 0"/><geometry><box size="0.35329 0.45843 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.16559 0.00000 -0.02619" rpy="0 0 0"/><mass value="2.90521"/><inertia ixx="0.051967" ixy="0" ixz="0" iyy="0.034448" iyz="0" izz="0.069704"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42443 0.18578"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42443 0.18578"/></geometry></collision>
    <visual><origin xyz="-0.17165 0.00000 -0.07739" rpy="0 0 0"/><geometry><box size="0.31329 0.41843 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17165 0.00000 -0.07739" rpy="0 0 0"/><geometry><box size="0.31329 0.41843 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17165 0.20171 0.00000" rpy="0 0 0"/><geometry><box size="0.31329 0.01500 0.16978"/></geometry></visual>
    <collision><origin xyz="-0.17165 0.20171 0.00000" rpy="0 0 0"/><geometry><box size="0.31329 0.01500 0.16978"/></geometry></collision>
    <visual><origin xyz="-0.17165 -0.20171 0.00000" rpy="0 0 0"/><geometry><box size="0.31329 0.01500 0.16978"/></geometry></visual>
    <collision><origin xyz="-0.17165 -0.20171 0.00000" rpy="0 0 0"/><geometry><box size="0.31329 0.01500 0.16978"/></geometry></collision>
    <visual><origin xyz="-0.32079 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.41843 0.16978"/></geometry></visual>
    <collision><origin xyz="-0.32079 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.41843 0.16978"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04185 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04895"/><inertia ixx="0.000094" ixy="0" ixz="0" iyy="0.000015" iyz="0" izz="0.000107"/></inertial>
    <visual><origin xyz="0.04927 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01861 0.15073 0.01861"/></geometry></visual>
    <collision><origin xyz="0.04927 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01861 0.15073 0.01861"/></geometry></collision>
    <visual><origin xyz="0.01998 0.05676 0.00000" rpy="0 0 0"/><geometry><box size="0.03996 0.01489 0.01489"/></geometry></visual>
    <collision><origin xyz="0.01998 0.05676 0.00000" rpy="0 0 0"/><geometry><box size="0.03996 0.01489 0.01489"/></geometry></collision>
    <visual><origin xyz="0.01998 -0.05676 0.00000" rpy="0 0 0"/><geometry><box size="0.03996 0.01489 0.01489"/></geometry></visual>
    <collision><origin xyz="0.01998 -0.05676 0.00000" rpy="0 0 0"/><geometry><box size="0.03996 0.01489 0.01489"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.16559 0.00000 -0.02619" rpy="0 0 0"/><mass value="2.90521"/><inertia ixx="0.051967" ixy="0" ixz="0" iyy="0.034448" iyz="0" izz="0.069704"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42443 0.18578"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42443 0.18578"/></geometry></collision>
    <visual><origin xyz="-0.17165 0.00000 -0.07739" rpy="0 0 0"/><geometry><box size="0.31329 0.41843 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17165 0.00000 -0.07739" rpy="0 0 0"/><geometry><box size="0.31329 0.41843 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17165 0.20171 0.00000" rpy="0 0 0"/><geometry><box size="0.31329 0.01500 0.16978"/></geometry></visual>
    <collision><origin xyz="-0.17165 0.20171 0.00000" rpy="0 0 0"/><geometry><box size="0.31329 0.01500 0.16978"/></geometry></collision>
    <visual><origin xyz="-0.17165 -0.20171 0.00000" rpy="0 0 0"/><geometry><box size="0.31329 0.01500 0.16978"/></geometry></visual>
    <collision><origin xyz="-0.17165 -0.20171 0.00000" rpy="0 0 0"/><geometry><box size="0.31329 0.01500 0.16978"/></geometry></collision>
    <visual><origin xyz="-0.32079 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.41843 0.16978"/></geometry></visual>
    <collision><origin xyz="-0.32079 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.41843 0.16978"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03992 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04360"/><inertia ixx="0.000084" ixy="0" ixz="0" iyy="0.000012" iyz="0" izz="0.000094"/></inertial>
    <visual><origin xyz="0.04667 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01769 0.15063 0.01769"/></geometry></visual>
    <collision><origin xyz="0.04667 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01769 0.15063 0.01769"/></geometry></collision>
    <visual><origin xyz="0.01891 0.05762 0.00000" rpy="0 0 0"/><geometry><box size="0.03782 0.01415 0.01415"/></geometry></visual>
    <collision><origin xyz="0.01891 0.05762 0.00000" rpy="0 0 0"/><geometry><box size="0.03782 0.01415 0.01415"/></geometry></collision>
    <visual><origin xyz="0.01891 -0.05762 0.00000" rpy="0 0 0"/><geometry><box size="0.03782 0.01415 0.01415"/></geometry></visual>
    <collision><origin xyz="0.01891 -0.05762 0.00000" rpy="0 0 0"/><geometry><box size="0.03782 0.01415 0.01415"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.17665 0.00000 0.16047" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.26630" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.02120" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.17665 0.00000 0.36525" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.26630" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.01768" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
