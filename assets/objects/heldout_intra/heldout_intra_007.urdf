<?xml version="1.0"?>
<robot name="heldout_intra_007">
  <link name="base">
    <inertial><origin xyz="-0.03546 0.00000 0.22588" rpy="0 0 0"/><mass value="6.07939"/><inertia ixx="0.220942" ixy="0" ixz="0" iyy="0.195865" iyz="0" izz="0.150425"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35173 0.41618 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35173 0.41618 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.50524" rpy="0 0 0"/><geometry><box size="0.35173 0.41618 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.50524" rpy="0 0 0"/><geometry><box size="0.35173 0.41618 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.20059 0.25637" rpy="0 0 0"/><geometry><box size="0.35173 0.01500 0.51274"/></geometry></visual>
    <collision><origin xyz="0.00000 0.20059 0.25637" rpy="0 0 0"/><geometry><box size="0.35173 0.01500 0.51274"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.20059 0.25637" rpy="0 0 0"/><geometry><box size="0.35173 0.01500 0.51274"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.20059 0.25637" rpy="0 0 0"/><geometry><box size="0.35173 0.01500 0.51274"/></geometry></collision>
    <visual><origin xyz="-0.16836 0.00000 0.25637" rpy="0 0 0"/><geometry><box size="0.01500 0.41618 0.51274"/></geometry></visual>
    <collision><origin xyz="-0.16836 0.00000 0.25637" rpy="0 0 0"/><geometry><box size="0.01500 0.41618 0.51274"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.04533" rpy="0 0 0"/><geometry><box size="0.35173 0.41618 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.04533" rpy="0 0 0"/><geometry><box size="0.35173 0.41618 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.20609 0.22621" rpy="0 0 0"/><mass value="1.38623"/><inertia ixx="0.042854" ixy="0" ixz="0" iyy="0.023254" iyz="0" izz="0.019652"/></inertial>
    <visual><origin xyz="0.00750 -0.20609 0.22621" rpy="0 0 0"/><geometry><box size="0.01500 0.41218 0.44842"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.20609 0.22621" rpy="0 0 0"/><geometry><box size="0.01500 0.41218 0.44842"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02050 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02234"/><inertia ixx="0.000006" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000006"/></inertial>
    <visual><origin xyz="0.02050 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01574" length="0.04099"/></geometry></visual>
    <collision><origin xyz="0.02050 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01574" length="0.04099"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.17586 0.20809 0.04533" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.35226 0.20213" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
