<?xml version="1.0"?>
<robot name="train_023">
  <link name="base">
    <inertial><origin xyz="-0.03559 0.00000 0.19326" rpy="0 0 0"/><mass value="7.18480"/><inertia ixx="0.229137" ixy="0" ixz="0" iyy="0.242584" iyz="0" izz="0.240429"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.46045 0.43538 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.46045 0.43538 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.43199" rpy="0 0 0"/><geometry><box size="0.46045 0.43538 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.43199" rpy="0 0 0"/><geometry><box size="0.46045 0.43538 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.21019 0.21974" rpy="0 0 0"/><geometry><box size="0.46045 0.01500 0.43949"/></geometry></visual>
    <collision><origin xyz="0.00000 0.21019 0.21974" rpy="0 0 0"/><geometry><box size="0.46045 0.01500 0.43949"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.21019 0.21974" rpy="0 0 0"/><geometry><box size="0.46045 0.01500 0.43949"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.21019 0.21974" rpy="0 0 0"/><geometry><box size="0.46045 0.01500 0.43949"/></geometry></collision>
    <visual><origin xyz="-0.22272 0.00000 0.21974" rpy="0 0 0"/><geometry><box size="0.01500 0.43538 0.43949"/></geometry></visual>
    <collision><origin xyz="-0.22272 0.00000 0.21974" rpy="0 0 0"/><geometry><box size="0.01500 0.43538 0.43949"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06154" rpy="0 0 0"/><geometry><box size="0.46045 0.43538 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06154" rpy="0 0 0"/><geometry><box size="0.46045 0.43538 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.21569 0.18148" rpy="0 0 0"/><mass value="1.16133"/><inertia ixx="0.030479" ixy="0" ixz="0" iyy="0.012491" iyz="0" izz="0.018031"/></inertial>
    <visual><origin xyz="0.00750 -0.21569 0.18148" rpy="0 0 0"/><geometry><box size="0.01500 0.43138 0.35895"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.21569 0.18148" rpy="0 0 0"/><geometry><box size="0.01500 0.43138 0.35895"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02003 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02727"/><inertia ixx="0.000007" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000007"/></inertial>
    <visual><origin xyz="0.02003 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01760" length="0.04006"/></geometry></visual>
    <collision><origin xyz="0.02003 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01760" length="0.04006"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.23022 0.21769 0.06154" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.36328 0.15854" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
