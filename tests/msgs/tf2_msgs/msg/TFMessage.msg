# tf2_msgs/TFMessage (ROS 2 geometry2): what /tf and /tf_static carry. PyPI has no rclpy
# package for it; tests/typesupport.sh builds one from this definition.
geometry_msgs/TransformStamped[] transforms
