<?xml version="1.0"?>
<robot name="heldout_inter_016">
  <link name="base">
    <inertial><origin xyz="-0.03987 0.00000 0.24684" rpy="0 0 0"/><mass value="8.40051"/><inertia ixx="0.342827" ixy="0" ixz="0" iyy="0.383269" iyz="0" izz="0.292688"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.48779 0.42446 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.48779 0.42446 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.54888" rpy="0 0 0"/><geometry><box size="0.48779 0.42446 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.54888" rpy="0 0 0"/><geometry><box size="0.48779 0.42446 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.20473 0.27819" rpy="0 0 0"/><geometry><box size="0.48779 0.01500 0.55638"/></geometry></visual>
    <collision><origin xyz="0.00000 0.20473 0.27819" rpy="0 0 0"/><geometry><box size="0.48779 0.01500 0.55638"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.20473 0.27819" rpy="0 0 0"/><geometry><box size="0.48779 0.01500 0.55638"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.20473 0.27819" rpy="0 0 0"/><geometry><box size="0.48779 0.01500 0.55638"/></geometry></collision>
    <visual><origin xyz="-0.23639 0.00000 0.27819" rpy="0 0 0"/><geometry><box size="0.01500 0.42446 0.55638"/></geometry></visual>
    <collision><origin xyz="-0.23639 0.00000 0.27819" rpy="0 0 0"/><geometry><box size="0.01500 0.42446 0.55638"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06617" rpy="0 0 0"/><geometry><box size="0.48779 0.42446 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06617" rpy="0 0 0"/><geometry><box size="0.48779 0.42446 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.21023 0.23761" rpy="0 0 0"/><mass value="1.48594"/><inertia ixx="0.049386" ixy="0" ixz="0" iyy="0.027523" iyz="0" izz="0.021919"/></inertial>
    <visual><origin xyz="0.00750 0.21023 0.23761" rpy="0 0 0"/><geometry><box size="0.01500 0.42046 0.47121"/></geometry></visual>
    <collision><origin xyz="0.00750 0.21023 0.23761" rpy="0 0 0"/><geometry><box size="0.01500 0.42046 0.47121"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01564 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04610"/><inertia ixx="0.000142" ixy="0" ixz="0" iyy="0.000145" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.01564 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03128 0.01097 0.19197"/></geometry></visual>
    <collision><origin xyz="0.01564 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03128 0.01097 0.19197"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.24389 -0.21223 0.06617" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.40546 0.23761" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
