"""Golden CDR vectors from real ROS 2 (rclpy's serialize_message) for every twinloop message type.

  golden.py dump OUT.json    writes {type: {"cdr": hex, "value": fields}} for non-trivial values
  golden.py check IN.json    deserializes {type: hex} (bytes our encoder produced) with rclpy and
                             compares them field by field with the same values (NaN-aware)
"""
import json
import math
import sys

from rclpy.serialization import deserialize_message, serialize_message
from builtin_interfaces.msg import Duration, Time
from geometry_msgs.msg import (Point, PointStamped, Pose, PoseStamped, Quaternion, Transform,
                               TransformStamped, Vector3)
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import (CameraInfo, CompressedImage, Image, JointState, PointCloud2,
                             PointField, RegionOfInterest)
from std_msgs.msg import Bool, ColorRGBA, Float64, Header, String
from std_srvs.srv import SetBool, Trigger
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint
from visualization_msgs.msg import Marker, MarkerArray, MeshFile, UVCoordinate

NAN, INF = float("nan"), float("inf")


def header(frame="panda_link0", sec=1_700_000_123, nsec=987_654_321):
    return Header(stamp=Time(sec=sec, nanosec=nsec), frame_id=frame)


def marker(i):
    return Marker(header=header("obj", 5, 6), ns="gapart_boxes", id=i, type=Marker.LINE_LIST,
                  action=Marker.ADD,
                  pose=Pose(position=Point(x=0.5, y=-0.25, z=1.0),
                            orientation=Quaternion(x=0.0, y=0.0, z=0.7071067811865476, w=0.7071067811865476)),
                  scale=Vector3(x=0.01, y=0.0, z=0.0), color=ColorRGBA(r=1.0, g=0.5, b=0.0, a=0.75),
                  lifetime=Duration(sec=0, nanosec=500_000_000), frame_locked=True,
                  points=[Point(x=0.1, y=0.2, z=0.3), Point(x=-1.0, y=INF, z=NAN)],
                  colors=[ColorRGBA(r=0.125, g=0.25, b=0.375, a=1.0)], texture_resource="tex://x",
                  texture=CompressedImage(header=header("t"), format="png", data=bytes([9, 8, 7])),
                  uv_coordinates=[UVCoordinate(u=0.5, v=0.25)], text="handle", mesh_resource="",
                  mesh_file=MeshFile(filename="m.stl", data=bytes([1, 2, 3, 4, 5])),
                  mesh_use_embedded_materials=False)


def values():
    tf = TransformStamped(header=header("panda_link0"), child_frame_id="camera_top_color_optical_frame",
                          transform=Transform(translation=Vector3(x=0.6, y=0.0, z=1.2),
                                              rotation=Quaternion(x=1.0, y=0.0, z=0.0, w=0.0)))
    return {
        "builtin_interfaces/msg/Time": Time(sec=-5, nanosec=999_999_999),
        "builtin_interfaces/msg/Duration": Duration(sec=3, nanosec=7),
        "std_msgs/msg/Header": header("a_frame_with_odd_len"),
        "std_msgs/msg/String": String(data="héllo wörld, odd"),
        "std_msgs/msg/Float64": Float64(data=NAN),
        "std_msgs/msg/Bool": Bool(data=True),
        "std_msgs/msg/ColorRGBA": ColorRGBA(r=0.25, g=-INF, b=1.0, a=0.5),
        "geometry_msgs/msg/Point": Point(x=1.5, y=-INF, z=1e-300),
        "geometry_msgs/msg/Vector3": Vector3(x=-0.0, y=2.0, z=NAN),
        "geometry_msgs/msg/Quaternion": Quaternion(x=0.1, y=0.2, z=0.3, w=0.9273618495495704),
        "geometry_msgs/msg/Pose": Pose(position=Point(x=0.3, y=0.0, z=0.5), orientation=Quaternion(x=1.0, y=0.0, z=0.0, w=0.0)),
        "geometry_msgs/msg/PointStamped": PointStamped(header=header("o"), point=Point(x=0.61, y=0.05, z=0.42)),
        "geometry_msgs/msg/PoseStamped": PoseStamped(header=header("panda_link0x"), pose=Pose(position=Point(x=0.4, y=0.1, z=0.3))),
        "geometry_msgs/msg/Transform": tf.transform,
        "geometry_msgs/msg/TransformStamped": tf,
        "sensor_msgs/msg/Image": Image(header=header("camera_top_color_optical_frame"), height=3, width=5,
                                       encoding="rgb8", is_bigendian=0, step=15, data=bytes(range(45))),
        "sensor_msgs/msg/CompressedImage": CompressedImage(header=header("c"), format="jpeg", data=bytes([255, 216, 0])),
        "sensor_msgs/msg/RegionOfInterest": RegionOfInterest(x_offset=1, y_offset=2, height=3, width=4, do_rectify=True),
        "sensor_msgs/msg/CameraInfo": CameraInfo(header=header("cam"), height=480, width=640, distortion_model="plumb_bob",
                                                 d=[0.1, -0.2, 0.0, 0.001, 0.0],
                                                 k=[600.0, 0.0, 320.5, 0.0, 601.0, 240.5, 0.0, 0.0, 1.0],
                                                 r=[1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0],
                                                 p=[600.0, 0, 320.5, 0, 0, 601.0, 240.5, 0, 0, 0, 1.0, 0],
                                                 binning_x=1, binning_y=2,
                                                 roi=RegionOfInterest(x_offset=3, y_offset=0, height=7, width=9, do_rectify=False)),
        "sensor_msgs/msg/PointField": PointField(name="rgb", offset=12, datatype=PointField.FLOAT32, count=1),
        "sensor_msgs/msg/PointCloud2": PointCloud2(header=header("panda_link0"), height=1, width=3,
                                                   fields=[PointField(name=n, offset=4 * i, datatype=7, count=1)
                                                           for i, n in enumerate(["x", "y", "z", "rgb"])],
                                                   is_bigendian=False, point_step=16, row_step=48,
                                                   data=bytes(range(48)), is_dense=True),
        "sensor_msgs/msg/JointState": JointState(header=header(""), name=[f"panda_joint{i}" for i in range(1, 8)] + ["x"],
                                                 position=[0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, NAN],
                                                 velocity=[INF, -INF, 1.0], effort=[]),
        "trajectory_msgs/msg/JointTrajectoryPoint": JointTrajectoryPoint(positions=[0.1, 0.2, 0.3], velocities=[0.0],
                                                                         accelerations=[], effort=[1.0, 2.0],
                                                                         time_from_start=Duration(sec=0, nanosec=33_333_333)),
        "trajectory_msgs/msg/JointTrajectory": JointTrajectory(
            header=header("odd"), joint_names=["panda_joint1", "j2", "joint_three"],
            points=[JointTrajectoryPoint(positions=[0.1, 0.2, 0.3], velocities=[0.5, 0.5, 0.5],
                                         time_from_start=Duration(sec=1, nanosec=2)),
                    JointTrajectoryPoint(positions=[NAN, 1.0, 2.0], time_from_start=Duration(sec=2, nanosec=0))]),
        "tf2_msgs/msg/TFMessage": None,  # tf2_msgs is not on PyPI: checked by the MCAP readers instead
        "rosgraph_msgs/msg/Clock": Clock(clock=Time(sec=42, nanosec=1)),
        "visualization_msgs/msg/UVCoordinate": UVCoordinate(u=0.125, v=NAN),
        "visualization_msgs/msg/MeshFile": MeshFile(filename="a.dae", data=bytes([0, 1, 2])),
        "visualization_msgs/msg/Marker": marker(3),
        "visualization_msgs/msg/MarkerArray": MarkerArray(markers=[marker(1), marker(2)]),
        "std_srvs/srv/Trigger_Request": Trigger.Request(),
        "std_srvs/srv/Trigger_Response": Trigger.Response(success=True, message="enabled"),
        "std_srvs/srv/SetBool_Request": SetBool.Request(data=True),
        "std_srvs/srv/SetBool_Response": SetBool.Response(success=False, message="not allowed: e-stop"),
    }


def to_plain(v):
    """Message -> JSON-safe tree; non-finite floats become strings 'nan', 'inf', '-inf'."""
    if hasattr(v, "get_fields_and_field_types"):
        return {k: to_plain(getattr(v, k)) for k in v.get_fields_and_field_types()}
    if isinstance(v, (bytes, bytearray)):
        return list(v)
    if isinstance(v, float):
        return v if math.isfinite(v) else ("nan" if math.isnan(v) else ("inf" if v > 0 else "-inf"))
    if hasattr(v, "tolist"):
        return to_plain(v.tolist())
    if isinstance(v, (list, tuple)):
        return [to_plain(x) for x in v]
    return v


def main():
    mode, path = sys.argv[1], sys.argv[2]
    vals = {k: v for k, v in values().items() if v is not None}
    if mode == "dump":
        out = {k: {"cdr": serialize_message(v).hex(), "value": to_plain(v)} for k, v in vals.items()}
        json.dump(out, open(path, "w"), indent=1)
        return
    ours = json.load(open(path))
    bad = 0
    for name, hexbytes in ours.items():
        msg = vals[name]
        got = deserialize_message(bytes.fromhex(hexbytes), type(msg))
        if to_plain(got) != to_plain(msg):
            bad += 1
            print(f"MISMATCH {name}: rclpy read {to_plain(got)} want {to_plain(msg)}")
    missing = set(vals) - set(ours)
    for m in sorted(missing):
        print(f"MISSING {m}")
    print(f"checked {len(ours)} types with rclpy, {bad} mismatches, {len(missing)} missing")
    sys.exit(1 if bad or missing else 0)


if __name__ == "__main__":
    main()
