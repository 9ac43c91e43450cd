<?xml version="1.0"?>
<package format="3">
  <name>twinloop_msgs</name>
  <version>0.1.0</version>
  <description>The message types of twinloop's own topics: the controller's and policy's input records, the twin's task, the policy's identity, the gripper goals sent, status and timing reports.</description>
  <maintainer email="twinloop@example.com">twinloop</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
