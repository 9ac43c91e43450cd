//! QoS profiles as rosbag2 stores them in the `offered_qos_profiles` channel metadata.
//!
//! Written with integer enums (the only form Humble parses); read in both the integer and the
//! string form (`reliable`, `keep_last`, ...) that Jazzy and later write.

use serde_yaml::{Mapping, Value};

use crate::BagError;

/// `rmw_qos_history_policy_e` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum History {
    SystemDefault = 0,
    KeepLast = 1,
    KeepAll = 2,
    Unknown = 3,
}

/// `rmw_qos_reliability_policy_e` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reliability {
    SystemDefault = 0,
    Reliable = 1,
    BestEffort = 2,
    Unknown = 3,
    BestAvailable = 4,
}

/// `rmw_qos_durability_policy_e` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Durability {
    SystemDefault = 0,
    TransientLocal = 1,
    Volatile = 2,
    Unknown = 3,
    BestAvailable = 4,
}

/// `rmw_qos_liveliness_policy_e` values (2, manual-by-node, is deprecated and never offered).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Liveliness {
    SystemDefault = 0,
    Automatic = 1,
    ManualByTopic = 3,
    Unknown = 4,
    BestAvailable = 5,
}

/// An `rmw_time_t`: seconds and nanoseconds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct QosDuration {
    pub sec: u64,
    pub nsec: u64,
}

impl QosDuration {
    /// `RMW_DURATION_INFINITE` as rosbag2 serializes it (i64::MAX nanoseconds).
    pub const INFINITE: QosDuration = QosDuration {
        sec: 9_223_372_036,
        nsec: 854_775_807,
    };
    /// Zero means "unspecified / use the default" to rmw.
    pub const UNSPECIFIED: QosDuration = QosDuration { sec: 0, nsec: 0 };

    pub fn from_ns(ns: u64) -> Self {
        QosDuration {
            sec: ns / 1_000_000_000,
            nsec: ns % 1_000_000_000,
        }
    }
}

/// One publisher's offered QoS.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct QosProfile {
    pub history: History,
    pub depth: u32,
    pub reliability: Reliability,
    pub durability: Durability,
    pub deadline: QosDuration,
    pub lifespan: QosDuration,
    pub liveliness: Liveliness,
    pub liveliness_lease_duration: QosDuration,
    pub avoid_ros_namespace_conventions: bool,
}

impl Default for QosProfile {
    /// What rosbag2 stores for a default rclcpp publisher (reliable, volatile, keep-last 10).
    fn default() -> Self {
        QosProfile {
            history: History::KeepLast,
            depth: 10,
            reliability: Reliability::Reliable,
            durability: Durability::Volatile,
            deadline: QosDuration::INFINITE,
            lifespan: QosDuration::INFINITE,
            liveliness: Liveliness::Automatic,
            liveliness_lease_duration: QosDuration::INFINITE,
            avoid_ros_namespace_conventions: false,
        }
    }
}

impl QosProfile {
    /// Latched: transient-local keep-last 1, what `/tf_static` needs to latch on playback.
    pub fn latched() -> Self {
        QosProfile {
            durability: Durability::TransientLocal,
            depth: 1,
            ..Self::default()
        }
    }

    /// Best-effort keep-last `depth` (sensor data).
    pub fn sensor_data(depth: u32) -> Self {
        QosProfile {
            reliability: Reliability::BestEffort,
            depth,
            ..Self::default()
        }
    }
}

fn duration_value(d: QosDuration) -> Value {
    let mut m = Mapping::new();
    m.insert("sec".into(), d.sec.into());
    m.insert("nsec".into(), d.nsec.into());
    Value::Mapping(m)
}

/// Serializes profiles to the YAML list rosbag2 stores in `offered_qos_profiles`, integer enums.
pub fn qos_profiles_to_yaml(profiles: &[QosProfile]) -> String {
    if profiles.is_empty() {
        // rosbag2 stores an empty string, not `[]`, for a topic without publishers.
        return String::new();
    }
    let list: Vec<Value> = profiles
        .iter()
        .map(|p| {
            let mut m = Mapping::new();
            m.insert("history".into(), (p.history as u64).into());
            m.insert("depth".into(), u64::from(p.depth).into());
            m.insert("reliability".into(), (p.reliability as u64).into());
            m.insert("durability".into(), (p.durability as u64).into());
            m.insert("deadline".into(), duration_value(p.deadline));
            m.insert("lifespan".into(), duration_value(p.lifespan));
            m.insert("liveliness".into(), (p.liveliness as u64).into());
            m.insert(
                "liveliness_lease_duration".into(),
                duration_value(p.liveliness_lease_duration),
            );
            m.insert(
                "avoid_ros_namespace_conventions".into(),
                p.avoid_ros_namespace_conventions.into(),
            );
            Value::Mapping(m)
        })
        .collect();
    // Serializing a tree of plain scalars cannot fail; fall back to empty rather than panic.
    serde_yaml::to_string(&list)
        .map(|s| s.trim_end().to_string())
        .unwrap_or_default()
}

fn bad(msg: String) -> BagError {
    BagError::Qos(msg)
}

/// Reads an enum written either as an integer or as its lower-case rmw name.
fn enum_field<T: Copy>(
    m: &Mapping,
    key: &str,
    table: &[(u64, &str, T)],
    unknown: T,
) -> Result<T, BagError> {
    match m.get(key) {
        None => Ok(unknown),
        Some(Value::Number(n)) => {
            let n = n
                .as_u64()
                .ok_or_else(|| bad(format!("`{key}` is not a non-negative integer: {n}")))?;
            Ok(table
                .iter()
                .find(|(i, _, _)| *i == n)
                .map(|e| e.2)
                .unwrap_or(unknown))
        }
        Some(Value::String(s)) => {
            let s = s.to_ascii_lowercase();
            Ok(table
                .iter()
                .find(|(_, name, _)| *name == s)
                .map(|e| e.2)
                .unwrap_or(unknown))
        }
        Some(other) => Err(bad(format!("`{key}` has an unexpected value {other:?}"))),
    }
}

fn uint_field(m: &Mapping, key: &str) -> Result<u64, BagError> {
    match m.get(key) {
        None => Ok(0),
        Some(Value::Number(n)) => n
            .as_u64()
            .ok_or_else(|| bad(format!("`{key}` is not a non-negative integer: {n}"))),
        Some(other) => Err(bad(format!("`{key}` is not an integer: {other:?}"))),
    }
}

fn duration_field(m: &Mapping, key: &str) -> Result<QosDuration, BagError> {
    match m.get(key) {
        None => Ok(QosDuration::UNSPECIFIED),
        Some(Value::Mapping(d)) => Ok(QosDuration {
            sec: uint_field(d, "sec")?,
            nsec: uint_field(d, "nsec")?,
        }),
        Some(other) => Err(bad(format!(
            "`{key}` is not a {{sec, nsec}} mapping: {other:?}"
        ))),
    }
}

/// Parses `offered_qos_profiles` (integer or string enums); an empty string means no profiles.
pub fn qos_profiles_from_yaml(text: &str) -> Result<Vec<QosProfile>, BagError> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    let value: Value = serde_yaml::from_str(text).map_err(|e| bad(format!("not YAML: {e}")))?;
    let Value::Sequence(items) = value else {
        return Err(bad("offered_qos_profiles is not a YAML list".into()));
    };
    items
        .iter()
        .map(|item| {
            let Value::Mapping(m) = item else {
                return Err(bad(format!("QoS entry is not a mapping: {item:?}")));
            };
            let depth = uint_field(m, "depth")?;
            Ok(QosProfile {
                history: enum_field(m, "history", HISTORY, History::Unknown)?,
                depth: u32::try_from(depth)
                    .map_err(|_| bad(format!("depth {depth} does not fit u32")))?,
                reliability: enum_field(m, "reliability", RELIABILITY, Reliability::Unknown)?,
                durability: enum_field(m, "durability", DURABILITY, Durability::Unknown)?,
                deadline: duration_field(m, "deadline")?,
                lifespan: duration_field(m, "lifespan")?,
                liveliness: enum_field(m, "liveliness", LIVELINESS, Liveliness::Unknown)?,
                liveliness_lease_duration: duration_field(m, "liveliness_lease_duration")?,
                avoid_ros_namespace_conventions: matches!(
                    m.get("avoid_ros_namespace_conventions"),
                    Some(Value::Bool(true))
                ),
            })
        })
        .collect()
}

/// The enums' rmw numbers and names, as rosbag2 writes and reads them.
const HISTORY: &[(u64, &str, History)] = &[
    (0, "system_default", History::SystemDefault),
    (1, "keep_last", History::KeepLast),
    (2, "keep_all", History::KeepAll),
];
const RELIABILITY: &[(u64, &str, Reliability)] = &[
    (0, "system_default", Reliability::SystemDefault),
    (1, "reliable", Reliability::Reliable),
    (2, "best_effort", Reliability::BestEffort),
    (4, "best_available", Reliability::BestAvailable),
];
const DURABILITY: &[(u64, &str, Durability)] = &[
    (0, "system_default", Durability::SystemDefault),
    (1, "transient_local", Durability::TransientLocal),
    (2, "volatile", Durability::Volatile),
    (4, "best_available", Durability::BestAvailable),
];
const LIVELINESS: &[(u64, &str, Liveliness)] = &[
    (0, "system_default", Liveliness::SystemDefault),
    (1, "automatic", Liveliness::Automatic),
    (3, "manual_by_topic", Liveliness::ManualByTopic),
    (5, "best_available", Liveliness::BestAvailable),
];

/// The keys of a profile in a QoS override file (rclpy's `QoSProfile` arguments).
const PROFILE_KEYS: &[&str] = &[
    "history",
    "depth",
    "reliability",
    "durability",
    "deadline",
    "lifespan",
    "liveliness",
    "liveliness_lease_duration",
    "avoid_ros_namespace_conventions",
];

/// Reads an enum of an override file: by name or number, absent as `default`, anything else
/// an error naming the choices.
fn override_enum<T: Copy>(
    m: &Mapping,
    key: &str,
    table: &[(u64, &str, T)],
    default: T,
) -> Result<T, String> {
    let Some(v) = m.get(key) else {
        return Ok(default);
    };
    let found = match v {
        Value::Number(n) => n.as_u64().and_then(|n| table.iter().find(|e| e.0 == n)),
        Value::String(s) => {
            let s = s.to_ascii_lowercase();
            table.iter().find(|e| e.1 == s)
        }
        _ => None,
    };
    found.map(|e| e.2).ok_or_else(|| {
        let names: Vec<&str> = table.iter().map(|e| e.1).collect();
        format!(
            "`{key}: {}` is not one of {}",
            yaml_scalar(v),
            names.join(", ")
        )
    })
}

fn yaml_scalar(v: &Value) -> String {
    serde_yaml::to_string(v)
        .map(|s| s.trim().to_string())
        .unwrap_or_default()
}

/// Parses a QoS override file (`ros2 bag record|play --qos-profile-overrides-path`): a mapping
/// of topic names to profiles whose keys are all optional (absent: rmw's default profile,
/// reliable, volatile, keep-last 10, infinite durations); enums by name (`reliable`,
/// `transient_local`, ...) or number. An unknown key or value is an error naming the topic.
pub fn qos_overrides_from_yaml(
    text: &str,
) -> Result<std::collections::BTreeMap<String, QosProfile>, BagError> {
    let value: Value = serde_yaml::from_str(text).map_err(|e| bad(format!("not YAML: {e}")))?;
    let topics = match value {
        Value::Mapping(m) => m,
        Value::Null => Mapping::new(),
        _ => {
            return Err(bad(
                "a QoS override file maps topic names to profiles".into()
            ))
        }
    };
    let mut out = std::collections::BTreeMap::new();
    for (topic, profile) in &topics {
        let Value::String(topic) = topic else {
            return Err(bad(format!(
                "topic name {} is not a string",
                yaml_scalar(topic)
            )));
        };
        let at = |why: String| bad(format!("QoS override for {topic}: {why}"));
        let Value::Mapping(m) = profile else {
            return Err(at("not a mapping of QoS settings".into()));
        };
        if let Some(k) = m
            .keys()
            .find(|k| !k.as_str().is_some_and(|k| PROFILE_KEYS.contains(&k)))
        {
            return Err(at(format!(
                "unknown key `{}` (known: {})",
                yaml_scalar(k),
                PROFILE_KEYS.join(", ")
            )));
        }
        let d = QosProfile::default();
        let duration = |key: &str, default: QosDuration| match m.get(key) {
            None => Ok(default),
            Some(_) => duration_field(m, key).map_err(|e| at(e.to_string())),
        };
        let depth = match m.get("depth") {
            None => d.depth,
            Some(_) => u32::try_from(uint_field(m, "depth").map_err(|e| at(e.to_string()))?)
                .map_err(|_| at("depth does not fit 32 bits".into()))?,
        };
        out.insert(
            topic.clone(),
            QosProfile {
                history: override_enum(m, "history", HISTORY, d.history).map_err(at)?,
                depth,
                reliability: override_enum(m, "reliability", RELIABILITY, d.reliability)
                    .map_err(at)?,
                durability: override_enum(m, "durability", DURABILITY, d.durability).map_err(at)?,
                deadline: duration("deadline", d.deadline)?,
                lifespan: duration("lifespan", d.lifespan)?,
                liveliness: override_enum(m, "liveliness", LIVELINESS, d.liveliness).map_err(at)?,
                liveliness_lease_duration: duration(
                    "liveliness_lease_duration",
                    d.liveliness_lease_duration,
                )?,
                avoid_ros_namespace_conventions: match m.get("avoid_ros_namespace_conventions") {
                    None => false,
                    Some(Value::Bool(b)) => *b,
                    Some(v) => {
                        return Err(at(format!(
                            "avoid_ros_namespace_conventions is {}, not true or false",
                            yaml_scalar(v)
                        )))
                    }
                },
            },
        );
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overrides_take_names_or_numbers_and_default_the_rest() {
        let o = qos_overrides_from_yaml(
            "/tf_static:\n  durability: transient_local\n  depth: 1\n/cam:\n  reliability: 2\n  history: keep_last\n  deadline: {sec: 0, nsec: 500000000}\n",
        )
        .unwrap();
        let tf = o["/tf_static"];
        assert_eq!(
            (tf.durability, tf.depth, tf.reliability),
            (Durability::TransientLocal, 1, Reliability::Reliable)
        );
        let cam = o["/cam"];
        assert_eq!((cam.reliability, cam.depth), (Reliability::BestEffort, 10));
        assert_eq!(cam.deadline, QosDuration::from_ns(500_000_000));
        assert_eq!(cam.lifespan, QosDuration::INFINITE);
        assert!(qos_overrides_from_yaml("").unwrap().is_empty());
        let typo = qos_overrides_from_yaml("/a:\n  reliability: reliabel\n").unwrap_err();
        assert!(
            typo.to_string().contains("/a") && typo.to_string().contains("best_effort"),
            "{typo}"
        );
        let key = qos_overrides_from_yaml("/a:\n  relability: reliable\n").unwrap_err();
        assert!(
            key.to_string().contains("unknown key `relability`"),
            "{key}"
        );
        assert!(qos_overrides_from_yaml("- /a\n").is_err());
    }

    #[test]
    fn writes_rosbag2_humble_layout() {
        let want = "- history: 1\n  depth: 1\n  reliability: 1\n  durability: 1\n  deadline:\n    sec: 9223372036\n    nsec: 854775807\n  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n  liveliness: 1\n  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n  avoid_ros_namespace_conventions: false";
        assert_eq!(qos_profiles_to_yaml(&[QosProfile::latched()]), want);
    }

    #[test]
    fn round_trips_integer_form() {
        let profiles = [
            QosProfile::default(),
            QosProfile::latched(),
            QosProfile::sensor_data(5),
        ];
        let yaml = qos_profiles_to_yaml(&profiles);
        assert!(yaml.contains("history: 1"), "{yaml}");
        assert!(yaml.contains("durability: 1"), "{yaml}");
        assert!(yaml.contains("sec: 9223372036"), "{yaml}");
        assert_eq!(qos_profiles_from_yaml(&yaml).unwrap(), profiles);
    }

    #[test]
    fn parses_jazzy_string_form() {
        let yaml = "- history: keep_last\n  depth: 1\n  reliability: best_effort\n  durability: transient_local\n  deadline:\n    sec: 0\n    nsec: 0\n  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n  liveliness: automatic\n  liveliness_lease_duration:\n    sec: 0\n    nsec: 0\n  avoid_ros_namespace_conventions: false\n";
        let p = qos_profiles_from_yaml(yaml).unwrap();
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].history, History::KeepLast);
        assert_eq!(p[0].reliability, Reliability::BestEffort);
        assert_eq!(p[0].durability, Durability::TransientLocal);
        assert_eq!(p[0].liveliness, Liveliness::Automatic);
        assert_eq!(p[0].lifespan, QosDuration::INFINITE);
    }

    #[test]
    fn empty_and_garbage() {
        assert!(qos_profiles_from_yaml("").unwrap().is_empty());
        assert_eq!(qos_profiles_to_yaml(&[]), "");
        assert!(qos_profiles_from_yaml("{a: [").is_err());
        assert!(qos_profiles_from_yaml("42").is_err());
        assert!(qos_profiles_from_yaml("- depth: -3").is_err());
        assert!(qos_profiles_from_yaml("- depth: 99999999999").is_err());
        // Unknown names degrade to Unknown rather than failing the whole bag.
        let p = qos_profiles_from_yaml("- history: sideways").unwrap();
        assert_eq!(p[0].history, History::Unknown);
    }
}
