<?xml version="1.0"?>
<robot name="heldout_intra_018">
  <link name="base">
    <inertial><origin xyz="-0.03604 0.00000 0.23807" rpy="0 0 0"/><mass value="6.27233"/><inertia ixx="0.235605" ixy="0" ixz="0" iyy="0.205962" iyz="0" izz="0.161714"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35544 0.42784 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35544 0.42784 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.50990" rpy="0 0 0"/><geometry><box size="0.35544 0.42784 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.50990" rpy="0 0 0"/><geometry><box size="0.35544 0.42784 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.20642 0.25870" rpy="0 0 0"/><geometry><box size="0.35544 0.01500 0.51740"/></geometry></visual>
    <collision><origin xyz="0.00000 0.20642 0.25870" rpy="0 0 0"/><geometry><box size="0.35544 0.01500 0.51740"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.20642 0.25870" rpy="0 0 0"/><geometry><box size="0.35544 0.01500 0.51740"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.20642 0.25870" rpy="0 0 0"/><geometry><box size="0.35544 0.01500 0.51740"/></geometry></collision>
    <visual><origin xyz="-0.17022 0.00000 0.25870" rpy="0 0 0"/><geometry><box size="0.01500 0.42784 0.51740"/></geometry></visual>
    <collision><origin xyz="-0.17022 0.00000 0.25870" rpy="0 0 0"/><geometry><box size="0.01500 0.42784 0.51740"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.11686" rpy="0 0 0"/><geometry><box size="0.35544 0.42784 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.11686" rpy="0 0 0"/><geometry><box size="0.35544 0.42784 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.21192 0.19277" rpy="0 0 0"/><mass value="1.21284"/><inertia ixx="0.032869" ixy="0" ixz="0" iyy="0.014736" iyz="0" izz="0.018179"/></inertial>
    <visual><origin xyz="0.00750 0.21192 0.19277" rpy="0 0 0"/><geometry><box size="0.01500 0.42384 0.38154"/></geometry></visual>
    <collision><origin xyz="0.00750 0.21192 0.19277" rpy="0 0 0"/><geometry><box size="0.01500 0.42384 0.38154"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04127 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03095"/><inertia ixx="0.000038" ixy="0" ixz="0" iyy="0.000046" iyz="0" izz="0.000009"/></inertial>
    <visual><origin xyz="0.05028 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01589 0.01589 0.12091"/></geometry></visual>
    <collision><origin xyz="0.05028 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01589 0.01589 0.12091"/></geometry></collision>
    <visual><origin xyz="0.02116 0.00000 0.04456" rpy="0 0 0"/><geometry><box size="0.04233 0.01271 0.01271"/></geometry></visual>
    <collision><origin xyz="0.02116 0.00000 0.04456" rpy="0 0 0"/><geometry><box size="0.04233 0.01271 0.01271"/></geometry></collision>
    <visual><origin xyz="0.02116 0.00000 -0.04456" rpy="0 0 0"/><geometry><box size="0.04233 0.01271 0.01271"/></geometry></visual>
    <collision><origin xyz="0.02116 0.00000 -0.04456" rpy="0 0 0"/><geometry><box size="0.04233 0.01271 0.01271"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.17772 -0.21392 0.11686" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.35443 0.15762" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
