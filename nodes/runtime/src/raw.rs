//! Untyped topics: subscribe to or publish any type as its raw CDR payload, for tools that do
//! not know the type at compile time (`topic echo`, `bag record`, `bag play`). Payloads carry
//! their 4-byte encapsulation header, exactly as rosbag2 stores them.

use crate::node::RuntimeError;
use ros2_client::QosProfile;
use rustdds::no_key::{DataWriter, SimpleDataReader};
use rustdds::{QosPolicies, RepresentationIdentifier, TopicKind};
use std::convert::Infallible;

/// A serialized message: encapsulation header + CDR body.
#[derive(Clone, Debug, PartialEq)]
pub struct RawMessage {
    pub payload: Vec<u8>,
    /// When the writer stamped it (DDS source timestamp), if it did.
    pub source_time_ns: Option<i64>,
}

pub struct RawAdapter;

#[derive(Clone)]
pub struct RawDecoder;

impl rustdds::no_key::DeserializerAdapter<Vec<u8>> for RawAdapter {
    type Error = Infallible;
    type Decoded = Vec<u8>;
    fn supported_encodings() -> &'static [RepresentationIdentifier] {
        &[
            RepresentationIdentifier::CDR_LE,
            RepresentationIdentifier::CDR_BE,
        ]
    }
    fn transform_decoded(decoded: Vec<u8>) -> Vec<u8> {
        decoded
    }
}

impl rustdds::no_key::DefaultDecoder<Vec<u8>> for RawAdapter {
    type Decoder = RawDecoder;
    const DECODER: RawDecoder = RawDecoder;
}

impl<'de> rustdds::no_key::Decode<'de, Vec<u8>> for RawDecoder {
    type Error = Infallible;
    fn decode_bytes(
        self,
        input: &'de [u8],
        encoding: RepresentationIdentifier,
    ) -> Result<Vec<u8>, Infallible> {
        let mut payload = Vec::with_capacity(input.len() + 4);
        payload.extend_from_slice(&encoding.to_bytes());
        payload.extend_from_slice(&[0, 0]);
        payload.extend_from_slice(input);
        Ok(payload)
    }
}

impl rustdds::no_key::SerializerAdapter<Vec<u8>> for RawAdapter {
    type Error = Infallible;
    fn output_encoding() -> RepresentationIdentifier {
        RepresentationIdentifier::CDR_LE
    }
    /// The caller strips the header (see [`RawPublisher::publish`]).
    fn to_bytes(value: &Vec<u8>) -> Result<bytes::Bytes, Infallible> {
        Ok(bytes::Bytes::copy_from_slice(value))
    }
}

/// `pkg/msg/Name` -> the DDS type name ROS 2 uses (`pkg::msg::dds_::Name_`).
pub fn dds_type_name(ros_type: &str) -> Option<String> {
    let (pkg, name) = twinloop_msgs::split_type_name(ros_type)?;
    let kind = if ros_type.contains("/srv/") {
        "srv"
    } else {
        "msg"
    };
    Some(format!("{pkg}::{kind}::dds_::{name}_"))
}

/// The reverse of [`dds_type_name`].
pub fn ros_type_name(dds_type: &str) -> Option<String> {
    let parts: Vec<&str> = dds_type.split("::").collect();
    match parts.as_slice() {
        [pkg, kind, "dds_", name] => Some(format!(
            "{pkg}/{kind}/{}",
            name.strip_suffix('_').unwrap_or(name)
        )),
        _ => None,
    }
}

/// ROS topic `/a/b` -> DDS topic `rt/a/b`.
pub fn dds_topic_name(ros_topic: &str) -> String {
    format!("rt{ros_topic}")
}

pub fn ros_topic_name(dds_topic: &str) -> Option<&str> {
    dds_topic.strip_prefix("rt").filter(|t| t.starts_with('/'))
}

/// A DDS call's error, as the runtime reports it.
fn dds_error(e: impl std::fmt::Debug) -> RuntimeError {
    RuntimeError::Dds(format!("{e:?}"))
}

/// The DDS QoS and topic of an absolute ROS topic name and type.
fn topic(
    ctx: &ros2_client::Context,
    ros_topic: &str,
    ros_type: &str,
    qos: &QosProfile,
) -> Result<(QosPolicies, rustdds::Topic), RuntimeError> {
    let q: QosPolicies = qos.into();
    let ty = dds_type_name(ros_type).ok_or_else(|| RuntimeError::Name {
        name: ros_type.into(),
        reason: "not a pkg/msg/Type name".into(),
    })?;
    let t = ctx
        .domain_participant()
        .create_topic(dds_topic_name(ros_topic), ty, &q, TopicKind::NoKey)
        .map_err(dds_error)?;
    Ok((q, t))
}

pub struct RawSubscription {
    reader: SimpleDataReader<Vec<u8>, RawAdapter>,
    _subscriber: rustdds::Subscriber,
}

impl RawSubscription {
    /// Subscribes to an absolute topic name with the given type and QoS.
    pub fn new(
        ctx: &ros2_client::Context,
        ros_topic: &str,
        ros_type: &str,
        qos: &QosProfile,
    ) -> Result<Self, RuntimeError> {
        let (q, t) = topic(ctx, ros_topic, ros_type, qos)?;
        let subscriber = ctx
            .domain_participant()
            .create_subscriber(&q)
            .map_err(dds_error)?;
        let reader = subscriber
            .create_simple_datareader_no_key::<Vec<u8>, RawAdapter>(&t, Some(q))
            .map_err(dds_error)?;
        Ok(RawSubscription {
            reader,
            _subscriber: subscriber,
        })
    }

    /// The reader's ROS GID, to list it under a node (`ros2_client::Node::register_reader`).
    pub fn gid(&self) -> ros2_client::Gid {
        self.reader.guid().into()
    }

    /// The next message, if one has arrived.
    pub fn take(&self) -> Result<Option<RawMessage>, RuntimeError> {
        match self.reader.try_take_one() {
            Ok(Some(change)) => Ok(Some(RawMessage {
                source_time_ns: change.write_options.source_timestamp().map(timestamp_ns),
                payload: change.sample,
            })),
            Ok(None) => Ok(None),
            Err(e) => Err(dds_error(e)),
        }
    }
}

fn timestamp_ns(t: rustdds::Timestamp) -> i64 {
    let d = t.duration_since(rustdds::Timestamp::ZERO);
    d.to_nanoseconds()
}

pub struct RawPublisher {
    writer: DataWriter<Vec<u8>, RawAdapter>,
    _publisher: rustdds::Publisher,
    matched: std::sync::atomic::AtomicUsize,
}

impl RawPublisher {
    pub fn new(
        ctx: &ros2_client::Context,
        ros_topic: &str,
        ros_type: &str,
        qos: &QosProfile,
    ) -> Result<Self, RuntimeError> {
        let (q, t) = topic(ctx, ros_topic, ros_type, qos)?;
        let publisher = ctx
            .domain_participant()
            .create_publisher(&q)
            .map_err(dds_error)?;
        let writer = publisher
            .create_datawriter_no_key::<Vec<u8>, RawAdapter>(&t, Some(q))
            .map_err(dds_error)?;
        Ok(RawPublisher {
            writer,
            _publisher: publisher,
            matched: Default::default(),
        })
    }

    /// The writer's ROS GID, to list it under a node (`ros2_client::Node::register_writer`).
    pub fn gid(&self) -> ros2_client::Gid {
        rustdds::RTPSEntity::guid(&self.writer).into()
    }

    /// Publishes a payload with its encapsulation header (little-endian CDR only).
    pub fn publish(&self, payload: &[u8]) -> Result<(), RuntimeError> {
        if payload.len() < 4 || payload[..2] != [0x00, 0x01] {
            return Err(RuntimeError::Dds(
                "only little-endian CDR payloads can be republished".into(),
            ));
        }
        self.writer
            .write(payload[4..].to_vec(), None)
            .map_err(dds_error)
    }

    /// How many subscriptions this writer has matched (so a player can wait for its readers),
    /// from the writer's publication-matched status events.
    pub fn matched_subscriptions(&self) -> usize {
        use rustdds::StatusEvented;
        use std::sync::atomic::Ordering;
        while let Some(status) = self.writer.try_recv_status() {
            if let rustdds::DataWriterStatus::PublicationMatched { current, .. } = status {
                self.matched
                    .store(current.count().max(0) as usize, Ordering::Relaxed);
            }
        }
        self.matched.load(Ordering::Relaxed)
    }

    /// Waits until every matched reliable reader acknowledged what was written, or `max_wait`
    /// passed; true if all acknowledged.
    pub fn wait_for_acknowledgments(&self, max_wait: std::time::Duration) -> bool {
        self.writer
            .wait_for_acknowledgments(max_wait)
            .unwrap_or(false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn type_and_topic_names() {
        assert_eq!(
            dds_type_name("sensor_msgs/msg/Image").unwrap(),
            "sensor_msgs::msg::dds_::Image_"
        );
        assert_eq!(
            ros_type_name("sensor_msgs::msg::dds_::Image_").unwrap(),
            "sensor_msgs/msg/Image"
        );
        assert_eq!(ros_type_name("weird"), None);
        assert_eq!(dds_topic_name("/a/b"), "rt/a/b");
        assert_eq!(ros_topic_name("rt/a/b"), Some("/a/b"));
        assert_eq!(ros_topic_name("rq/a/bRequest"), None);
    }

    // The patched ros2-client (nodes/vendor/ros2-client/PATCHES.md): a raw endpoint registered
    // with a node is listed as that node's, so ROS 2 tools name its owner.
    #[test]
    fn raw_endpoints_registered_with_a_node_are_listed_as_its() {
        let ctx = ros2_client::Context::new().unwrap();
        let mut node = ctx
            .new_node(
                ros2_client::NodeName::new("/", "raw_owner").unwrap(),
                ros2_client::NodeOptions::new().start_parameter_services(false),
            )
            .unwrap();
        let qos = crate::qos::reliable();
        let sub = RawSubscription::new(&ctx, "/raw_owner_in", "std_msgs/msg/String", &qos).unwrap();
        let publ = RawPublisher::new(&ctx, "/raw_owner_out", "std_msgs/msg/String", &qos).unwrap();
        let info = node.entities_info();
        assert!(!info.readers().contains(&sub.gid()));
        node.register_reader(sub.gid());
        node.register_writer(publ.gid());
        let info = node.entities_info();
        assert!(info.readers().contains(&sub.gid()), "{:?}", info.readers());
        assert!(info.writers().contains(&publ.gid()), "{:?}", info.writers());
    }
}
