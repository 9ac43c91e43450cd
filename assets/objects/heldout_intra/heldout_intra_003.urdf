<?xml version="1.0"?>
<robot name="heldout_intra_003">
  <link name="base">
    <inertial><origin xyz="-0.04107 0.00000 0.22669" rpy="0 0 0"/><mass value="8.59359"/><inertia ixx="0.450532" ixy="0" ixz="0" iyy="0.297346" iyz="0" izz="0.376531"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.39489 0.60815 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.39489 0.60815 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.50169" rpy="0 0 0"/><geometry><box size="0.39489 0.60815 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.50169" rpy="0 0 0"/><geometry><box size="0.39489 0.60815 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.29657 0.25459" rpy="0 0 0"/><geometry><box size="0.39489 0.01500 0.50919"/></geometry></visual>
    <collision><origin xyz="0.00000 0.29657 0.25459" rpy="0 0 0"/><geometry><box size="0.39489 0.01500 0.50919"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.29657 0.25459" rpy="0 0 0"/><geometry><box size="0.39489 0.01500 0.50919"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.29657 0.25459" rpy="0 0 0"/><geometry><box size="0.39489 0.01500 0.50919"/></geometry></collision>
    <visual><origin xyz="-0.18995 0.00000 0.25459" rpy="0 0 0"/><geometry><box size="0.01500 0.60815 0.50919"/></geometry></visual>
    <collision><origin xyz="-0.18995 0.00000 0.25459" rpy="0 0 0"/><geometry><box size="0.01500 0.60815 0.50919"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.08819" rpy="0 0 0"/><geometry><box size="0.39489 0.60815 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.08819" rpy="0 0 0"/><geometry><box size="0.39489 0.60815 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.30207 0.20300" rpy="0 0 0"/><mass value="1.82150"/><inertia ixx="0.079933" ixy="0" ixz="0" iyy="0.024564" iyz="0" izz="0.055438"/></inertial>
    <visual><origin xyz="0.00750 -0.30207 0.20300" rpy="0 0 0"/><geometry><box size="0.01500 0.60415 0.40200"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.30207 0.20300" rpy="0 0 0"/><geometry><box size="0.01500 0.60415 0.40200"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02176 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01454"/><inertia ixx="0.000004" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.02176 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01233" length="0.04353"/></geometry></visual>
    <collision><origin xyz="0.02176 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01233" length="0.04353"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.19745 0.30407 0.08819" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.52530 0.23188" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
