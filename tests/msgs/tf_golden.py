"""tf2_msgs/TFMessage is not on PyPI as an rclpy package, so its golden vector comes from
rosbags' independent CDR implementation with its own Kilted definitions. Prints the hex CDR of
a fixed two-transform message (the Rust test builds the same values)."""
from rosbags.typesys import Stores, get_typestore

ts = get_typestore(Stores.ROS2_KILTED)
T = ts.types
Time = T["builtin_interfaces/msg/Time"]
Header = T["std_msgs/msg/Header"]
Vector3 = T["geometry_msgs/msg/Vector3"]
Quaternion = T["geometry_msgs/msg/Quaternion"]
Transform = T["geometry_msgs/msg/Transform"]
TransformStamped = T["geometry_msgs/msg/TransformStamped"]
TFMessage = T["tf2_msgs/msg/TFMessage"]


def ts_(parent, child, x, sec, nsec):
    return TransformStamped(header=Header(stamp=Time(sec=sec, nanosec=nsec), frame_id=parent), child_frame_id=child,
                            transform=Transform(translation=Vector3(x=x, y=-0.25, z=1.5),
                                                rotation=Quaternion(x=0.0, y=0.0, z=0.6, w=0.8)))


msg = TFMessage(transforms=[ts_("panda_link0", "camera_top_color_optical_frame", 0.5, 17, 3),
                            ts_("world", "odd", -1.0, 1, 999)])
print(ts.serialize_cdr(msg, "tf2_msgs/msg/TFMessage").hex())
