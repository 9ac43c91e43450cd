<?xml version="1.0"?>
<robot name="heldout_inter_023">
  <link name="base">
    <inertial><origin xyz="-0.03654 0.00000 0.28465" rpy="0 0 0"/><mass value="9.33791"/><inertia ixx="0.469595" ixy="0" ixz="0" iyy="0.471721" iyz="0" izz="0.281805"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42713 0.42392 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42713 0.42392 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.64347" rpy="0 0 0"/><geometry><box size="0.42713 0.42392 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.64347" rpy="0 0 0"/><geometry><box size="0.42713 0.42392 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.20446 0.32549" rpy="0 0 0"/><geometry><box size="0.42713 0.01500 0.65097"/></geometry></visual>
    <collision><origin xyz="0.00000 0.20446 0.32549" rpy="0 0 0"/><geometry><box size="0.42713 0.01500 0.65097"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.20446 0.32549" rpy="0 0 0"/><geometry><box size="0.42713 0.01500 0.65097"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.20446 0.32549" rpy="0 0 0"/><geometry><box size="0.42713 0.01500 0.65097"/></geometry></collision>
    <visual><origin xyz="-0.20606 0.00000 0.32549" rpy="0 0 0"/><geometry><box size="0.01500 0.42392 0.65097"/></geometry></visual>
    <collision><origin xyz="-0.20606 0.00000 0.32549" rpy="0 0 0"/><geometry><box size="0.01500 0.42392 0.65097"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06516" rpy="0 0 0"/><geometry><box size="0.42713 0.42392 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06516" rpy="0 0 0"/><geometry><box size="0.42713 0.42392 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.23483" rpy="0 0 0"/><geometry><box size="0.42713 0.42392 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.23483" rpy="0 0 0"/><geometry><box size="0.42713 0.42392 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.20253 0.00000 -0.02448" rpy="0 0 0"/><mass value="2.72514"/><inertia ixx="0.039682" ixy="0" ixz="0" iyy="0.041878" iyz="0" izz="0.071249"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.38992 0.15067"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.38992 0.15067"/></geometry></collision>
    <visual><origin xyz="-0.20856 0.00000 -0.05984" rpy="0 0 0"/><geometry><box size="0.38713 0.38392 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.20856 0.00000 -0.05984" rpy="0 0 0"/><geometry><box size="0.38713 0.38392 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.20856 0.18446 0.00000" rpy="0 0 0"/><geometry><box size="0.38713 0.01500 0.13467"/></geometry></visual>
    <collision><origin xyz="-0.20856 0.18446 0.00000" rpy="0 0 0"/><geometry><box size="0.38713 0.01500 0.13467"/></geometry></collision>
    <visual><origin xyz="-0.20856 -0.18446 0.00000" rpy="0 0 0"/><geometry><box size="0.38713 0.01500 0.13467"/></geometry></visual>
    <collision><origin xyz="-0.20856 -0.18446 0.00000" rpy="0 0 0"/><geometry><box size="0.38713 0.01500 0.13467"/></geometry></collision>
    <visual><origin xyz="-0.39463 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.38392 0.13467"/></geometry></visual>
    <collision><origin xyz="-0.39463 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.38392 0.13467"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03339 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02320"/><inertia ixx="0.000027" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000031"/></inertial>
    <visual><origin xyz="0.03949 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01447 0.11690 0.01447"/></geometry></visual>
    <collision><origin xyz="0.03949 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01447 0.11690 0.01447"/></geometry></collision>
    <visual><origin xyz="0.01613 0.04398 0.00000" rpy="0 0 0"/><geometry><box size="0.03226 0.01158 0.01158"/></geometry></visual>
    <collision><origin xyz="0.01613 0.04398 0.00000" rpy="0 0 0"/><geometry><box size="0.03226 0.01158 0.01158"/></geometry></collision>
    <visual><origin xyz="0.01613 -0.04398 0.00000" rpy="0 0 0"/><geometry><box size="0.03226 0.01158 0.01158"/></geometry></visual>
    <collision><origin xyz="0.01613 -0.04398 0.00000" rpy="0 0 0"/><geometry><box size="0.03226 0.01158 0.01158"/></geometry></collision>
  </link>
  <link name="door_1">
    <inertial><origin xyz="0.00750 0.20996 0.20057" rpy="0 0 0"/><mass value="1.25073"/><inertia ixx="0.034817" ixy="0" ixz="0" iyy="0.016462" iyz="0" izz="0.018402"/></inertial>
    <visual><origin xyz="0.00750 0.20996 0.20057" rpy="0 0 0"/><geometry><box size="0.01500 0.41992 0.39714"/></geometry></visual>
    <collision><origin xyz="0.00750 0.20996 0.20057" rpy="0 0 0"/><geometry><box size="0.01500 0.41992 0.39714"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03891 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04563"/><inertia ixx="0.000059" ixy="0" ixz="0" iyy="0.000070" iyz="0" izz="0.000014"/></inertial>
    <visual><origin xyz="0.04678 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01957 0.01957 0.12289"/></geometry></visual>
    <collision><origin xyz="0.04678 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01957 0.01957 0.12289"/></geometry></collision>
    <visual><origin xyz="0.01850 0.00000 0.04188" rpy="0 0 0"/><geometry><box size="0.03700 0.01565 0.01565"/></geometry></visual>
    <collision><origin xyz="0.01850 0.00000 0.04188" rpy="0 0 0"/><geometry><box size="0.03700 0.01565 0.01565"/></geometry></collision>
    <visual><origin xyz="0.01850 0.00000 -0.04188" rpy="0 0 0"/><geometry><box size="0.03700 0.01565 0.01565"/></geometry></visual>
    <collision><origin xyz="0.01850 0.00000 -0.04188" rpy="0 0 0"/><geometry><box size="0.03700 0.01565 0.01565"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.21356 0.00000 0.15000" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.32906" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.02932" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="door_1_joint" type="revolute">
    <parent link="base"/><child link="door_1"/>
    <origin xyz="0.21356 -0.21196 0.23483" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="door_1"/><child link="handle_1"/>
    <origin xyz="0.01500 0.35179 0.19399" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
