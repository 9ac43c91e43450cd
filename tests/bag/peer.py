"""Independent Python peers for the twinloop-bag tests: rclpy (real CDR), PyPI mcap,
mcap-ros2-support and rosbags. Each subcommand prints one JSON document on stdout."""

import hashlib
import json
import sys
from pathlib import Path

TYPES = ["std_msgs/msg/String", "sensor_msgs/msg/JointState", "sensor_msgs/msg/Image"]


def typestore():
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_KILTED)


def schemas():
    ts = typestore()
    return {t: ts.generate_msgdef(t, ros_version=2)[0] for t in TYPES}


def digest(data):
    return hashlib.sha256(bytes(data)).hexdigest()


def make_messages(n_images):
    """Real rclpy messages: (topic, type, log_ns, pub_ns, msg, expected-values dict)."""
    from sensor_msgs.msg import Image, JointState
    from std_msgs.msg import String

    t0 = 1_700_000_000_000_000_000
    out = []
    for i in range(20):
        m = String(data=f"hello {i} \u00e9")
        out.append(("/chatter", TYPES[0], t0 + i * 50_000_000, t0 + i * 50_000_000 - 1000, m, {"data": m.data}))
    for i in range(100):
        m = JointState()
        m.header.stamp.sec = 1_700_000_000 + i // 1000
        m.header.stamp.nanosec = (i % 1000) * 1_000_000
        m.header.frame_id = "panda_link0"
        m.name = [f"panda_joint{j + 1}" for j in range(7)]
        m.position = [0.1 * j + 0.001 * i for j in range(7)]
        m.velocity = [0.01 * j for j in range(7)]
        m.effort = [-1.5 * j for j in range(7)]
        exp = {"stamp": [m.header.stamp.sec, m.header.stamp.nanosec], "frame_id": m.header.frame_id,
               "name": list(m.name), "position": list(m.position), "velocity": list(m.velocity), "effort": list(m.effort)}
        out.append(("/joint_states", TYPES[1], t0 + i * 1_000_000 + 7, t0 + i * 1_000_000, m, exp))
    for i in range(n_images):
        m = Image(height=480, width=640, encoding="rgb8", is_bigendian=0, step=640 * 3)
        m.header.frame_id = "camera_color_optical_frame"
        m.data = bytes((j * 7 + i) % 251 for j in range(640 * 480 * 3))
        exp = {"height": 480, "width": 640, "encoding": "rgb8", "step": 1920, "frame_id": m.header.frame_id, "data_sha256": digest(m.data)}
        out.append(("/camera/color/image_raw", TYPES[2], t0 + i * 33_333_333 + 11, t0 + i * 33_333_333, m, exp))
    out.sort(key=lambda x: x[2])
    return out


def values(typ, msg):
    """The compared fields of a decoded message, from either decoder's objects."""
    if typ == TYPES[0]:
        return {"data": msg.data}
    if typ == TYPES[1]:
        return {"stamp": [msg.header.stamp.sec, msg.header.stamp.nanosec], "frame_id": msg.header.frame_id,
                "name": list(msg.name), "position": [float(x) for x in msg.position],
                "velocity": [float(x) for x in msg.velocity], "effort": [float(x) for x in msg.effort]}
    return {"height": msg.height, "width": msg.width, "encoding": msg.encoding, "step": msg.step,
            "frame_id": msg.header.frame_id, "data_sha256": digest(msg.data)}


def cmd_payloads(n_images):
    """Messages for our writer: CDR from rclpy.serialization, plus the values they hold."""
    from rclpy.serialization import serialize_message

    msgs = [{"topic": t, "type": ty, "log_time": lt, "publish_time": pt, "cdr": serialize_message(m).hex(), "values": v}
            for t, ty, lt, pt, m, v in make_messages(int(n_images))]
    return {"schemas": schemas(), "messages": msgs}


def cmd_decode(path):
    """Decodes a bag with mcap_ros2's decoder and with rosbags' AnyReader."""
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        profile = reader.get_header().profile
        mcap_ros2 = [{"topic": ch.topic, "type": sc.name, "log_time": m.log_time, "publish_time": m.publish_time,
                      "values": values(sc.name, dec), "qos": ch.metadata.get("offered_qos_profiles", "")}
                     for sc, ch, m, dec in reader.iter_decoded_messages(log_time_order=True)]
    from rosbags.highlevel import AnyReader

    rb = []
    with AnyReader([Path(path)]) as reader:
        qos = {c.topic: [q.durability.value for q in c.ext.offered_qos_profiles] for c in reader.connections}
        for conn, ts, raw in reader.messages():
            rb.append({"topic": conn.topic, "type": conn.msgtype, "log_time": ts,
                       "values": values(conn.msgtype, reader.deserialize(raw, conn.msgtype))})
    return {"profile": profile, "mcap_ros2": mcap_ros2, "rosbags": rb, "rosbags_durability": qos}


def raw_listing(path):
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        return [{"topic": ch.topic, "log_time": m.log_time, "publish_time": m.publish_time, "data": m.data.hex()}
                for _, ch, m in make_reader(f).iter_messages(log_time_order=True)]


def cmd_write_mcap_ros2(path, compression):
    """A bag from mcap_ros2.writer, messages written out of log-time order across topics."""
    from mcap.writer import CompressionType
    from mcap_ros2.writer import Writer

    comp = {"none": CompressionType.NONE, "zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4}[compression]
    defs = schemas()
    with open(path, "wb") as f:
        w = Writer(f, chunk_size=4096, compression=comp)
        sc = {t: w.register_msgdef(t, defs[t]) for t in TYPES[:2]}
        t0 = 1_650_000_000_000_000_000
        for i in range(300):
            w.write_message("/chatter", sc[TYPES[0]], {"data": f"m{i}"}, log_time=t0 + i * 10_000_000, publish_time=t0 + i, sequence=i)
            js = {"header": {"stamp": {"sec": 1, "nanosec": i}, "frame_id": "base"}, "name": ["a", "b"],
                  "position": [float(i), -1.0], "velocity": [], "effort": []}
            # Joint states logged 5 ms earlier than the string written before them.
            w.write_message("/joint_states", sc[TYPES[1]], js, log_time=t0 + i * 10_000_000 - 5_000_000, publish_time=t0, sequence=i)
        w.finish()
    return raw_listing(path)


def cmd_write_rosbags(outdir, compression):
    """A rosbag2 (v9, mcap storage) from rosbags' writer with real rclpy CDR payloads."""
    from rclpy.serialization import serialize_message
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.rosbag2.enums import CompressionFormat, CompressionMode

    ts = typestore()
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime

    inf = QosTime(9223372036, 854775807)
    latched = Qos(QosHistory.KEEP_LAST, 1, QosReliability.RELIABLE, QosDurability.TRANSIENT_LOCAL, inf, inf, QosLiveliness.AUTOMATIC, inf, False)
    w = Writer(Path(outdir), version=9, storage_plugin=StoragePlugin.MCAP)
    if compression != "none":
        w.set_compression(CompressionMode.MESSAGE, CompressionFormat.ZSTD)
    w.open()
    conns = {}
    for t, ty, lt, pt, m, v in make_messages(2):
        if t not in conns:
            qos = [latched] if t == "/chatter" else []
            conns[t] = w.add_connection(t, ty, typestore=ts, offered_qos_profiles=qos)
        w.write(conns[t], lt, serialize_message(m))
    w.close()
    files = sorted(str(p) for p in Path(outdir).glob("*.mcap"))
    return {"files": files, "messages": raw_listing(files[0])}


def cmd_count(path):
    """Message counts per topic from PyPI mcap's summary and from rosbags."""
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        counts = {}
        for _, ch, _ in make_reader(f).iter_messages():
            counts[ch.topic] = counts.get(ch.topic, 0) + 1
    from rosbags.highlevel import AnyReader

    with AnyReader([Path(path)]) as reader:
        rb = {c.topic: c.msgcount for c in reader.connections}
        start, end = reader.start_time, reader.end_time
    return {"mcap": counts, "rosbags": rb, "rosbags_start": start, "rosbags_end": end}


# Keys rosbag2's BagMetadata YAML decoder (rosbag2_storage/yaml.hpp) requires at version 8.
ROSBAG2_V8_KEYS = {
    "version": int, "storage_identifier": str, "duration": dict, "starting_time": dict,
    "message_count": int, "topics_with_message_count": list, "relative_file_paths": list,
    "compression_format": str, "compression_mode": str, "files": list, "custom_data": dict,
    "ros_distro": str,
}
ROSBAG2_TOPIC_KEYS = ("name", "type", "serialization_format", "offered_qos_profiles", "type_description_hash")


def metadata_problems(meta):
    """What rosbag2's version 8 decoder would miss in a bag metadata mapping."""
    problems = [k for k, ty in ROSBAG2_V8_KEYS.items() if not isinstance(meta.get(k), ty)]
    for t in meta.get("topics_with_message_count", []):
        tm = t.get("topic_metadata", {})
        problems += [f"topic {tm.get('name')}: {k}" for k in ROSBAG2_TOPIC_KEYS if not isinstance(tm.get(k), str)]
        if not isinstance(t.get("message_count"), int):
            problems.append(f"topic {tm.get('name')}: message_count")
    for fi in meta.get("files", []):
        problems += [f"files: {k}" for k in ("path", "starting_time", "duration", "message_count") if k not in fi]
    return problems


def cmd_rosbag2_dir(path):
    """A bag directory: its metadata.yaml checked against rosbag2's decoder, then the bag read
    by rosbags' rosbag2 reader (which follows metadata.yaml): topics, counts, messages in order."""
    import yaml
    from rosbags.rosbag2 import Reader

    meta = yaml.safe_load((Path(path) / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    with Reader(path) as r:
        listed = {c.topic: c.msgcount for c in r.connections}
        messages = [[c.topic, t, digest(raw)] for c, t, raw in r.messages()]
    return {"meta": meta, "problems": metadata_problems(meta), "rosbags_listed": listed, "messages": messages}


def cmd_rosbag2_metadata(path):
    """The `rosbag2` metadata record's serialized_metadata: checked against what rosbag2's
    decoder requires, then used as metadata.yaml of a rosbag2 directory that rosbags opens."""
    import shutil
    import tempfile

    import yaml
    from mcap.reader import make_reader
    from rosbags.rosbag2 import Reader

    with open(path, "rb") as f:
        records = [m.metadata for m in make_reader(f).iter_metadata() if m.name == "rosbag2"]
    assert len(records) == 1, records
    meta = yaml.safe_load(records[0]["serialized_metadata"])
    problems = metadata_problems(meta)
    with tempfile.TemporaryDirectory() as d:
        shutil.copy(path, Path(d) / Path(path).name)
        (Path(d) / "metadata.yaml").write_text(yaml.safe_dump({"rosbag2_bagfile_information": meta}))
        with Reader(d) as r:
            listed = {c.topic: c.msgcount for c in r.connections}
            qos = {c.topic: [[q.reliability.name, q.durability.name] for q in c.ext.offered_qos_profiles] for c in r.connections}
            read = {}
            for c, _, _ in r.messages():
                read[c.topic] = read.get(c.topic, 0) + 1
            start, end = r.start_time, r.end_time
    return {"meta": meta, "problems": problems, "ros_distro": records[0].get("ROS_DISTRO"),
            "rosbags_listed": listed, "rosbags_read": read, "rosbags_qos": qos,
            "rosbags_start": start, "rosbags_end": end}


if __name__ == "__main__":
    cmd, *args = sys.argv[1:]
    result = globals()["cmd_" + cmd.replace("-", "_")](*args)
    json.dump(result, sys.stdout)
