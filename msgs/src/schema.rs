//! Message definitions (.msg field lists and constants) and the `ros2msg` schema text that
//! rosbag2 writes into MCAP: the type's own definition followed by every dependency once,
//! depth-first, each after a line of 80 `=` and `MSG: pkg/Name`.

use thiserror::Error;

#[derive(Debug, Error, PartialEq)]
pub enum SchemaError {
    #[error("no message definition known for `{0}`")]
    Unknown(String),
    #[error("malformed field line `{line}` in {type_name}")]
    Malformed { type_name: String, line: String },
}

/// Definitions by full type name. Field lines only (plus constants and defaults): the schema
/// readers (rosbag2, rosbags, mcap_ros2, Foxglove) need nothing else.
const DEFINITIONS: &[(&str, &str)] = &[
    ("builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec\n"),
    ("builtin_interfaces/msg/Duration", "int32 sec\nuint32 nanosec\n"),
    ("std_msgs/msg/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"),
    ("std_msgs/msg/String", "string data\n"),
    ("std_msgs/msg/Float64", "float64 data\n"),
    ("std_msgs/msg/Bool", "bool data\n"),
    ("std_msgs/msg/ColorRGBA", "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n"),
    ("geometry_msgs/msg/Point", "float64 x\nfloat64 y\nfloat64 z\n"),
    ("geometry_msgs/msg/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"),
    ("geometry_msgs/msg/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"),
    ("geometry_msgs/msg/Pose", "Point position\nQuaternion orientation\n"),
    ("geometry_msgs/msg/PointStamped", "std_msgs/Header header\nPoint point\n"),
    ("geometry_msgs/msg/PoseStamped", "std_msgs/Header header\nPose pose\n"),
    ("geometry_msgs/msg/Transform", "Vector3 translation\nQuaternion rotation\n"),
    (
        "geometry_msgs/msg/TransformStamped",
        "std_msgs/Header header\nstring child_frame_id\nTransform transform\n",
    ),
    (
        "sensor_msgs/msg/Image",
        "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data\n",
    ),
    ("sensor_msgs/msg/CompressedImage", "std_msgs/Header header\nstring format\nuint8[] data\n"),
    (
        "sensor_msgs/msg/RegionOfInterest",
        "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n",
    ),
    (
        "sensor_msgs/msg/CameraInfo",
        "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\nfloat64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\nRegionOfInterest roi\n",
    ),
    (
        "sensor_msgs/msg/PointField",
        "uint8 INT8=1\nuint8 UINT8=2\nuint8 INT16=3\nuint8 UINT16=4\nuint8 INT32=5\nuint8 UINT32=6\nuint8 FLOAT32=7\nuint8 FLOAT64=8\nstring name\nuint32 offset\nuint8 datatype\nuint32 count\n",
    ),
    (
        "sensor_msgs/msg/PointCloud2",
        "std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\nbool is_bigendian\nuint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n",
    ),
    (
        "sensor_msgs/msg/JointState",
        "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n",
    ),
    (
        "trajectory_msgs/msg/JointTrajectoryPoint",
        "float64[] positions\nfloat64[] velocities\nfloat64[] accelerations\nfloat64[] effort\nbuiltin_interfaces/Duration time_from_start\n",
    ),
    (
        "trajectory_msgs/msg/JointTrajectory",
        "std_msgs/Header header\nstring[] joint_names\nJointTrajectoryPoint[] points\n",
    ),
    ("geometry_msgs/msg/Twist", "Vector3 linear\nVector3 angular\n"),
    (
        "trajectory_msgs/msg/MultiDOFJointTrajectoryPoint",
        "geometry_msgs/Transform[] transforms\ngeometry_msgs/Twist[] velocities\ngeometry_msgs/Twist[] accelerations\nbuiltin_interfaces/Duration time_from_start\n",
    ),
    (
        "trajectory_msgs/msg/MultiDOFJointTrajectory",
        "std_msgs/Header header\nstring[] joint_names\nMultiDOFJointTrajectoryPoint[] points\n",
    ),
    ("tf2_msgs/msg/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"),
    ("rosgraph_msgs/msg/Clock", "builtin_interfaces/Time clock\n"),
    ("visualization_msgs/msg/UVCoordinate", "float32 u\nfloat32 v\n"),
    ("visualization_msgs/msg/MeshFile", "string filename\nuint8[] data\n"),
    (
        "visualization_msgs/msg/Marker",
        "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\nint32 LINE_LIST=5\nint32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\nint32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\nint32 ARROW_STRIP=12\nint32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n\
std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\nbool frame_locked\ngeometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring texture_resource\nsensor_msgs/CompressedImage texture\nUVCoordinate[] uv_coordinates\nstring text\nstring mesh_resource\nMeshFile mesh_file\nbool mesh_use_embedded_materials\n",
    ),
    ("visualization_msgs/msg/MarkerArray", "Marker[] markers\n"),
    ("std_srvs/srv/Trigger_Request", "uint8 structure_needs_at_least_one_member\n"),
    ("std_srvs/srv/Trigger_Response", "bool success\nstring message\n"),
    ("std_srvs/srv/SetBool_Request", "bool data\n"),
    ("std_srvs/srv/SetBool_Response", "bool success\nstring message\n"),
];

const PRIMITIVES: &[&str] = &[
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32",
    "uint32", "int64", "uint64", "string", "wstring",
];

/// Normalizes `pkg/Name` or `pkg/msg/Name` to `pkg/msg/Name`.
pub fn normalize_type_name(name: &str) -> String {
    match crate::split_type_name(name) {
        Some((pkg, n)) if !name.contains("/srv/") && !name.contains("/action/") => {
            format!("{pkg}/msg/{n}")
        }
        _ => name.to_string(),
    }
}

/// The definition text of a known type (either `pkg/msg/Name` or `pkg/Name`).
pub fn definition(type_name: &str) -> Option<&'static str> {
    let full = normalize_type_name(type_name);
    all_definitions().find(|(n, _)| *n == full).map(|(_, d)| *d)
}

/// All known full type names with definitions (message types plus their nested types).
pub fn known_types() -> impl Iterator<Item = &'static str> {
    all_definitions().map(|(n, _)| *n)
}

fn all_definitions() -> impl Iterator<Item = &'static (&'static str, &'static str)> {
    DEFINITIONS
        .iter()
        .chain(crate::twinloop::DEFINITIONS)
        .chain(crate::cell::DEFINITIONS)
        .chain(crate::rosbag2::DEFINITIONS)
}

/// A parsed field (constants are skipped).
#[derive(Debug, Clone, PartialEq)]
pub struct FieldDef {
    pub name: String,
    /// Base type: a primitive name or a full `pkg/msg/Name`.
    pub base_type: String,
    pub array: ArrayKind,
    /// The default value the definition gives (`float64 w 1`), as written.
    pub default: Option<String>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ArrayKind {
    Scalar,
    Fixed(usize),
    /// Unbounded or bounded (`[<=N]`) sequence: both carry a length on the wire.
    Sequence,
}

/// Parses the fields of a definition of `type_name` (used to resolve same-package references).
pub fn parse_fields(type_name: &str, text: &str) -> Result<Vec<FieldDef>, SchemaError> {
    let pkg = crate::split_type_name(type_name)
        .map(|(p, _)| p)
        .unwrap_or("");
    let mut fields = Vec::new();
    for raw in text.lines() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let mut tokens = line.split_whitespace();
        let (Some(ty), Some(name_tok)) = (tokens.next(), tokens.next()) else {
            return Err(SchemaError::Malformed {
                type_name: type_name.into(),
                line: raw.into(),
            });
        };
        // Constants are `TYPE NAME=VALUE`; the type token itself may hold `<=` (bounds).
        if line[ty.len()..].contains('=') {
            continue;
        }
        let (base, array) = match ty.find('[') {
            None => (ty, ArrayKind::Scalar),
            Some(i) => {
                let inner = ty[i + 1..].trim_end_matches(']');
                let kind = if inner.is_empty() || inner.starts_with("<=") {
                    ArrayKind::Sequence
                } else {
                    inner
                        .parse()
                        .map(ArrayKind::Fixed)
                        .map_err(|_| SchemaError::Malformed {
                            type_name: type_name.into(),
                            line: raw.into(),
                        })?
                };
                (&ty[..i], kind)
            }
        };
        // Bounded strings (`string<=10`) are strings on the wire.
        let base = base.split("<=").next().unwrap_or(base);
        let base_type = if PRIMITIVES.contains(&base) {
            base.to_string()
        } else if base == "Header" {
            "std_msgs/msg/Header".to_string()
        } else if base.contains('/') {
            normalize_type_name(base)
        } else {
            format!("{pkg}/msg/{base}")
        };
        let rest = line[ty.len()..].trim_start()[name_tok.len()..].trim();
        fields.push(FieldDef {
            name: name_tok.to_string(),
            base_type,
            array,
            default: (!rest.is_empty()).then(|| rest.to_string()),
        });
    }
    Ok(fields)
}

/// The full `ros2msg` schema text for MCAP (definition plus dependencies, depth-first).
pub fn ros2msg_schema(type_name: &str) -> Result<String, SchemaError> {
    ros2msg_schema_with(type_name, &|t| definition(t).map(str::to_string))
}

/// Like [`ros2msg_schema`], with definitions from `lookup` (e.g. user-supplied ones).
pub fn ros2msg_schema_with(
    type_name: &str,
    lookup: &dyn Fn(&str) -> Option<String>,
) -> Result<String, SchemaError> {
    let root = normalize_type_name(type_name);
    let text = lookup(&root).ok_or_else(|| SchemaError::Unknown(root.clone()))?;
    let mut out = text.clone();
    let mut seen = vec![root.clone()];
    append_deps(&root, &text, lookup, &mut seen, &mut out)?;
    Ok(out)
}

fn append_deps(
    type_name: &str,
    text: &str,
    lookup: &dyn Fn(&str) -> Option<String>,
    seen: &mut Vec<String>,
    out: &mut String,
) -> Result<(), SchemaError> {
    for field in parse_fields(type_name, text)? {
        if PRIMITIVES.contains(&field.base_type.as_str()) || seen.contains(&field.base_type) {
            continue;
        }
        let dep = field.base_type;
        let dep_text = lookup(&dep).ok_or_else(|| SchemaError::Unknown(dep.clone()))?;
        seen.push(dep.clone());
        let short = dep.replacen("/msg/", "/", 1);
        out.push_str(&format!("\n{}\nMSG: {short}\n{dep_text}", "=".repeat(80)));
        append_deps(&dep, &dep_text, lookup, seen, out)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_and_constants() {
        let f = parse_fields(
            "sensor_msgs/msg/PointField",
            definition("sensor_msgs/PointField").unwrap(),
        )
        .unwrap();
        assert_eq!(f.len(), 4);
        assert_eq!(f[2].name, "datatype");
        let c = parse_fields(
            "sensor_msgs/msg/CameraInfo",
            definition("sensor_msgs/msg/CameraInfo").unwrap(),
        )
        .unwrap();
        assert_eq!(c[4].array, ArrayKind::Sequence);
        assert_eq!(c[5].array, ArrayKind::Fixed(9));
        assert_eq!(c[10].base_type, "sensor_msgs/msg/RegionOfInterest");
        let spaced = parse_fields("x/msg/Y", "uint8 A = 1\nint32 b\nstring<=5 s\n").unwrap();
        assert_eq!(spaced.len(), 2);
        assert_eq!(spaced[1].base_type, "string");
    }

    #[test]
    fn schema_lists_each_dependency_once_depth_first() {
        let s = ros2msg_schema("sensor_msgs/msg/PointCloud2").unwrap();
        let headers: Vec<&str> = s.lines().filter(|l| l.starts_with("MSG: ")).collect();
        assert_eq!(
            headers,
            [
                "MSG: std_msgs/Header",
                "MSG: builtin_interfaces/Time",
                "MSG: sensor_msgs/PointField"
            ]
        );
        let m = ros2msg_schema("visualization_msgs/msg/MarkerArray").unwrap();
        assert_eq!(m.matches("MSG: std_msgs/Header\n").count(), 1);
        assert!(m.contains("MSG: visualization_msgs/Marker\n"));
        assert!(m.contains("MSG: sensor_msgs/CompressedImage\n"));
        assert_eq!(
            ros2msg_schema("nope/msg/X"),
            Err(SchemaError::Unknown("nope/msg/X".into()))
        );
    }
}
