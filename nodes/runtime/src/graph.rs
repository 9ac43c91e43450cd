//! What the DDS graph holds right now, in ROS terms: topics with their types and the QoS each
//! publisher offers (so tools can subscribe compatibly, and bags can record the offered QoS).

use crate::raw::{ros_topic_name, ros_type_name};
use ros2_client::qos::{Durability, History, Reliability};
use ros2_client::QosProfile;
use rustdds::policy;
use std::collections::BTreeMap;

/// The QoS a discovered publisher offers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OfferedQos {
    pub reliable: bool,
    pub transient_local: bool,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct TopicInfo {
    /// Absolute ROS name, e.g. `/joint_states`.
    pub name: String,
    /// Every type seen on it (more than one is a misconfiguration worth showing).
    pub types: Vec<String>,
    pub publishers: Vec<OfferedQos>,
    pub subscriptions: usize,
}

impl TopicInfo {
    /// A subscription QoS that matches every publisher: best effort if any offers only that,
    /// transient-local if all offer it (so latched data arrives).
    pub fn compatible_qos(&self) -> QosProfile {
        let reliable = !self.publishers.is_empty() && self.publishers.iter().all(|p| p.reliable);
        let latched =
            !self.publishers.is_empty() && self.publishers.iter().all(|p| p.transient_local);
        let mut q = crate::qos::reliable().history(History::KeepLast { depth: 100 });
        if !reliable {
            q = q.reliability(Reliability::BestEffort);
        }
        if latched {
            q = q.durability(Durability::TransientLocal);
        }
        q
    }
}

/// Topics (ROS `rt/` ones only) known to this participant.
pub fn topics(ctx: &ros2_client::Context) -> Vec<TopicInfo> {
    let dp = ctx.domain_participant();
    let mut map: BTreeMap<String, TopicInfo> = BTreeMap::new();
    let add_type = |map: &mut BTreeMap<String, TopicInfo>,
                    dds_topic: &str,
                    dds_type: &str|
     -> Option<String> {
        let name = ros_topic_name(dds_topic)?.to_string();
        let entry = map.entry(name.clone()).or_insert_with(|| TopicInfo {
            name: name.clone(),
            ..Default::default()
        });
        let ty = ros_type_name(dds_type).unwrap_or_else(|| dds_type.to_string());
        if !entry.types.contains(&ty) {
            entry.types.push(ty);
        }
        Some(name)
    };
    for w in dp.discovered_writers() {
        let d = &w.publication_topic_data;
        if let Some(name) = add_type(&mut map, &d.topic_name, &d.type_name) {
            let offered = OfferedQos {
                reliable: matches!(d.reliability, Some(policy::Reliability::Reliable { .. })),
                transient_local: matches!(
                    d.durability,
                    Some(
                        policy::Durability::TransientLocal
                            | policy::Durability::Transient
                            | policy::Durability::Persistent
                    )
                ),
            };
            if let Some(t) = map.get_mut(&name) {
                t.publishers.push(offered);
            }
        }
    }
    for r in dp.discovered_readers() {
        let d = &r.subscription_topic_data;
        if let Some(name) = add_type(&mut map, d.topic_name(), d.type_name()) {
            if let Some(t) = map.get_mut(&name) {
                t.subscriptions += 1;
            }
        }
    }
    for t in dp.discovered_topics() {
        add_type(&mut map, t.topic_name(), t.type_name());
    }
    map.into_values().collect()
}

/// One of this node's own publishers or subscriptions, for the QoS compatibility check.
#[derive(Clone, Debug)]
pub struct LocalEndpoint {
    pub topic: String,
    pub publisher: bool,
    pub qos: QosProfile,
}

fn describe(q: &rustdds::QosPolicies) -> String {
    let rel = match q.reliability() {
        Some(policy::Reliability::Reliable { .. }) => "reliable",
        Some(policy::Reliability::BestEffort) => "best_effort",
        None => "reliability unset",
    };
    let dur = match q.durability() {
        Some(policy::Durability::Volatile) | None => "volatile",
        Some(_) => "transient_local",
    };
    format!("{rel}/{dur}")
}

/// Remote endpoints whose QoS cannot match one of ours: `(key, message)` pairs, the key
/// stable per pair so callers report each once.
pub fn qos_incompatibilities(
    ctx: &ros2_client::Context,
    ours: &[LocalEndpoint],
) -> Vec<(String, String)> {
    use rustdds::RTPSEntity;
    let dp = ctx.domain_participant();
    let me = dp.guid().prefix;
    let mut out = Vec::new();
    let writers = dp.discovered_writers();
    let readers = dp.discovered_readers();
    for ep in ours {
        let dds_topic = crate::raw::dds_topic_name(&ep.topic);
        let ours_q: rustdds::QosPolicies = (&ep.qos).into();
        if ep.publisher {
            for r in readers
                .iter()
                .filter(|r| r.subscription_topic_data.topic_name() == &dds_topic)
            {
                let d = &r.subscription_topic_data;
                if d.key().prefix == me {
                    continue;
                }
                let requested = d.qos();
                if let Some(p) = ours_q.compliance_failure_wrt(&requested) {
                    out.push((
                        format!("pub {} {:?}", ep.topic, d.key()),
                        format!(
                            "QoS incompatible on {}: a subscription requests {} but we publish {} ({p:?}); it gets no data",
                            ep.topic,
                            describe(&requested),
                            describe(&ours_q)
                        ),
                    ));
                }
            }
        } else {
            for w in writers
                .iter()
                .filter(|w| w.publication_topic_data.topic_name == dds_topic)
            {
                let d = &w.publication_topic_data;
                if d.key.prefix == me {
                    continue;
                }
                let offered = d.qos();
                if let Some(p) = offered.compliance_failure_wrt(&ours_q) {
                    out.push((
                        format!("sub {} {:?}", ep.topic, d.key),
                        format!(
                            "QoS incompatible on {}: we subscribe {} but a publisher offers {} ({p:?}); we get no data from it",
                            ep.topic,
                            describe(&ours_q),
                            describe(&offered)
                        ),
                    ));
                }
            }
        }
    }
    out
}

/// A node as the graph knows it: its fully qualified name and the topics of its
/// subscriptions and publishers (ROS names), from `ros_discovery_info` joined with discovery.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NodeEndpoints {
    pub name: String,
    pub subscriptions: Vec<String>,
    pub publishers: Vec<String>,
}

/// Reads `ros_discovery_info` (which every ROS 2 participant publishes, latched, listing its
/// nodes with their readers and writers) for `wait`: every node seen.
fn discovery_info(
    ctx: &ros2_client::Context,
    wait: std::time::Duration,
    keep_going: impl Fn() -> bool,
) -> Result<Vec<ros2_client::entities_info::NodeEntitiesInfo>, crate::RuntimeError> {
    use ros2_client::entities_info::ParticipantEntitiesInfo;
    use ros2_client::ros2::policy as p;
    use rustdds::CDRDeserializerAdapter;
    let dds = |e: rustdds::dds::CreateError| crate::RuntimeError::Dds(format!("{e:?}"));
    let qos = rustdds::QosPolicyBuilder::new()
        .reliability(p::Reliability::Reliable {
            max_blocking_time: rustdds::Duration::from_millis(100),
        })
        .durability(p::Durability::TransientLocal)
        .history(p::History::KeepAll)
        .build();
    let dp = ctx.domain_participant();
    let topic = dp
        .create_topic(
            "ros_discovery_info".into(),
            "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_".into(),
            &qos,
            rustdds::TopicKind::NoKey,
        )
        .map_err(dds)?;
    let sub = dp.create_subscriber(&qos).map_err(dds)?;
    let reader = sub
        .create_simple_datareader_no_key::<ParticipantEntitiesInfo, CDRDeserializerAdapter<ParticipantEntitiesInfo>>(&topic, Some(qos))
        .map_err(dds)?;
    let deadline = std::time::Instant::now() + wait;
    let mut by_participant = BTreeMap::new();
    while std::time::Instant::now() < deadline && keep_going() {
        while let Ok(Some(change)) = reader.try_take_one() {
            let info = change.sample;
            // A participant republishes its whole node list on every change: keep the latest.
            by_participant.insert(info.gid(), info.nodes().clone());
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    Ok(by_participant.into_values().flatten().collect())
}

/// The GUIDs of a node's readers (`reader_gid_seq`) or writers (`writer_gid_seq`). The GIDs
/// are the DDS GUIDs' bytes; their fields are private, so they are read through the type's own
/// serde form (the .msg's field names).
fn node_gids(
    node: &ros2_client::entities_info::NodeEntitiesInfo,
    field: &str,
) -> Vec<rustdds::GUID> {
    serde_json::to_value(node)
        .ok()
        .and_then(|v| serde_json::from_value::<Vec<Vec<u8>>>(v.get(field)?.clone()).ok())
        .unwrap_or_default()
        .into_iter()
        .filter_map(|b| <[u8; 16]>::try_from(&b[..16.min(b.len())]).ok())
        .map(rustdds::GUID::from_bytes)
        .collect()
}

/// The nodes [`discovery_info`] sees, by name, with their topics.
pub fn nodes(
    ctx: &ros2_client::Context,
    wait: std::time::Duration,
    keep_going: impl Fn() -> bool,
) -> Result<Vec<NodeEndpoints>, crate::RuntimeError> {
    let dp = ctx.domain_participant();
    let infos = discovery_info(ctx, wait, keep_going)?;
    let topic_of = |guid: rustdds::GUID, endpoints: &[(rustdds::GUID, String)]| {
        endpoints
            .iter()
            .find(|(g, _)| *g == guid)
            .map(|(_, t)| t.clone())
    };
    let readers: Vec<(rustdds::GUID, String)> = dp
        .discovered_readers()
        .into_iter()
        .filter_map(|r| {
            let t = ros_topic_name(r.subscription_topic_data.topic_name())?.to_string();
            Some((r.reader_proxy.remote_reader_guid, t))
        })
        .collect();
    let writers: Vec<(rustdds::GUID, String)> = dp
        .discovered_writers()
        .into_iter()
        .filter_map(|w| {
            let t = ros_topic_name(&w.publication_topic_data.topic_name)?.to_string();
            Some((w.writer_proxy.remote_writer_guid, t))
        })
        .collect();
    let resolve =
        |list: Vec<rustdds::GUID>, endpoints: &[(rustdds::GUID, String)]| -> Vec<String> {
            let mut topics: Vec<String> = list
                .into_iter()
                .filter_map(|g| topic_of(g, endpoints))
                .collect();
            topics.sort();
            topics.dedup();
            topics
        };
    let mut all: Vec<NodeEndpoints> = infos
        .into_iter()
        .map(|n| NodeEndpoints {
            name: n.fully_qualified_name(),
            subscriptions: resolve(node_gids(&n, "reader_gid_seq"), &readers),
            publishers: resolve(node_gids(&n, "writer_gid_seq"), &writers),
        })
        .collect();
    all.sort_by(|a, b| a.name.cmp(&b.name));
    all.dedup_by(|a, b| a.name == b.name);
    Ok(all)
}

/// The fully qualified names of the nodes [`nodes`] sees, sorted.
pub fn node_names(
    ctx: &ros2_client::Context,
    wait: std::time::Duration,
    keep_going: impl Fn() -> bool,
) -> Result<Vec<String>, crate::RuntimeError> {
    Ok(nodes(ctx, wait, keep_going)?
        .into_iter()
        .map(|n| n.name)
        .collect())
}

/// One publisher or subscription of a topic, as `ros2 topic info -v` prints it.
#[derive(Clone, Debug, PartialEq)]
pub struct Endpoint {
    /// The node that owns it (from `ros_discovery_info`; `_NODE_NAME_UNKNOWN_` when no node
    /// lists it, as rmw says).
    pub node_name: String,
    pub node_namespace: String,
    pub type_name: String,
    pub publisher: bool,
    pub gid: [u8; 16],
    pub qos: EndpointQos,
}

/// The QoS an endpoint announces in discovery (DDS does not announce the history).
#[derive(Clone, Debug, PartialEq)]
pub struct EndpointQos {
    /// `None`: not announced.
    pub reliable: Option<bool>,
    pub transient_local: bool,
    /// `None`: infinite.
    pub lifespan_ns: Option<i64>,
    pub deadline_ns: Option<i64>,
    /// `AUTOMATIC`, `MANUAL_BY_PARTICIPANT` or `MANUAL_BY_TOPIC`.
    pub liveliness: &'static str,
    pub liveliness_lease_ns: Option<i64>,
}

impl EndpointQos {
    fn of(q: &rustdds::QosPolicies) -> Self {
        let finite =
            |d: rustdds::Duration| (d != rustdds::Duration::INFINITE).then(|| d.to_nanoseconds());
        let (liveliness, lease) = match q.liveliness() {
            Some(policy::Liveliness::Automatic { lease_duration }) => {
                ("AUTOMATIC", finite(lease_duration))
            }
            Some(policy::Liveliness::ManualByParticipant { lease_duration }) => {
                ("MANUAL_BY_PARTICIPANT", finite(lease_duration))
            }
            Some(policy::Liveliness::ManualByTopic { lease_duration }) => {
                ("MANUAL_BY_TOPIC", finite(lease_duration))
            }
            None => ("AUTOMATIC", None),
        };
        EndpointQos {
            reliable: q
                .reliability()
                .map(|r| matches!(r, policy::Reliability::Reliable { .. })),
            transient_local: !matches!(q.durability(), Some(policy::Durability::Volatile) | None),
            lifespan_ns: q.lifespan().and_then(|l| finite(l.duration)),
            deadline_ns: q.deadline().and_then(|d| finite(d.0)),
            liveliness,
            liveliness_lease_ns: lease,
        }
    }
}

/// The publishers and subscriptions of `topic` (a ROS name) other participants announce, and
/// this one's own, with the node of each, reading `ros_discovery_info` for `wait`.
pub fn endpoints(
    ctx: &ros2_client::Context,
    topic: &str,
    wait: std::time::Duration,
    keep_going: impl Fn() -> bool,
) -> Result<Vec<Endpoint>, crate::RuntimeError> {
    let dp = ctx.domain_participant();
    let mut owner: BTreeMap<rustdds::GUID, (String, String)> = BTreeMap::new();
    for n in discovery_info(ctx, wait, keep_going)? {
        for g in node_gids(&n, "reader_gid_seq")
            .into_iter()
            .chain(node_gids(&n, "writer_gid_seq"))
        {
            owner.insert(g, (n.name().to_string(), n.namespace().to_string()));
        }
    }
    let dds_topic = crate::raw::dds_topic_name(topic);
    let ros_type = |t: &str| ros_type_name(t).unwrap_or_else(|| t.to_string());
    let endpoint = |guid: rustdds::GUID, type_name: &str, publisher: bool, qos| {
        let (node_name, node_namespace) = owner.get(&guid).cloned().unwrap_or_else(|| {
            (
                "_NODE_NAME_UNKNOWN_".into(),
                "_NODE_NAMESPACE_UNKNOWN_".into(),
            )
        });
        Endpoint {
            node_name,
            node_namespace,
            type_name: ros_type(type_name),
            publisher,
            gid: guid.to_bytes(),
            qos: EndpointQos::of(&qos),
        }
    };
    let mut out = vec![];
    for w in dp.discovered_writers() {
        let d = &w.publication_topic_data;
        if d.topic_name == dds_topic {
            out.push(endpoint(d.key, &d.type_name, true, d.qos()));
        }
    }
    for r in dp.discovered_readers() {
        let d = &r.subscription_topic_data;
        if *d.topic_name() == dds_topic {
            out.push(endpoint(d.key(), d.type_name(), false, d.qos()));
        }
    }
    Ok(out)
}

/// A service or action name and type from a DDS request topic and type
/// (`rq/a/bRequest`, `pkg::srv::dds_::T_Request_` -> `/a/b`, `pkg/srv/T`).
fn service_of(dds_topic: &str, dds_type: &str) -> Option<(String, String)> {
    let name = dds_topic.strip_prefix("rq")?.strip_suffix("Request")?;
    let ty = ros_type_name(dds_type)?;
    Some((name.to_string(), ty.strip_suffix("_Request")?.to_string()))
}

/// Every service the graph offers or calls: `(name, type)`, sorted.
pub fn services(ctx: &ros2_client::Context) -> Vec<(String, String)> {
    let dp = ctx.domain_participant();
    let mut out: Vec<(String, String)> = dp
        .discovered_readers()
        .iter()
        .filter_map(|r| {
            service_of(
                r.subscription_topic_data.topic_name(),
                r.subscription_topic_data.type_name(),
            )
        })
        .chain(dp.discovered_writers().iter().filter_map(|w| {
            service_of(
                &w.publication_topic_data.topic_name,
                &w.publication_topic_data.type_name,
            )
        }))
        .filter(|(n, _)| !n.contains("/_action/"))
        .collect();
    out.sort();
    out.dedup();
    out
}

/// What `ros2 node info` lists for a node: `(name, type)` pairs in each section, sorted.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NodeInfo {
    pub name: String,
    pub subscribers: Vec<(String, String)>,
    pub publishers: Vec<(String, String)>,
    pub service_servers: Vec<(String, String)>,
    pub service_clients: Vec<(String, String)>,
    pub action_servers: Vec<(String, String)>,
    pub action_clients: Vec<(String, String)>,
}

/// The [`NodeInfo`] of every node `ros_discovery_info` lists within `wait`.
pub fn node_infos(
    ctx: &ros2_client::Context,
    wait: std::time::Duration,
    keep_going: impl Fn() -> bool,
) -> Result<Vec<NodeInfo>, crate::RuntimeError> {
    let dp = ctx.domain_participant();
    let infos = discovery_info(ctx, wait, keep_going)?;
    let readers: BTreeMap<rustdds::GUID, (String, String)> = dp
        .discovered_readers()
        .into_iter()
        .map(|r| {
            let d = &r.subscription_topic_data;
            (
                r.reader_proxy.remote_reader_guid,
                (d.topic_name().clone(), d.type_name().clone()),
            )
        })
        .collect();
    let writers: BTreeMap<rustdds::GUID, (String, String)> = dp
        .discovered_writers()
        .into_iter()
        .map(|w| {
            let d = &w.publication_topic_data;
            (
                w.writer_proxy.remote_writer_guid,
                (d.topic_name.clone(), d.type_name.clone()),
            )
        })
        .collect();
    let mut out = vec![];
    for n in infos {
        let mut info = NodeInfo {
            name: n.fully_qualified_name(),
            ..Default::default()
        };
        for (reading, gids) in [
            (true, node_gids(&n, "reader_gid_seq")),
            (false, node_gids(&n, "writer_gid_seq")),
        ] {
            let known = if reading { &readers } else { &writers };
            for (topic, ty) in gids.iter().filter_map(|g| known.get(g)) {
                if let Some(t) = ros_topic_name(topic) {
                    if !t.contains("/_action/") {
                        let entry = (
                            t.to_string(),
                            ros_type_name(ty).unwrap_or_else(|| ty.clone()),
                        );
                        if reading {
                            &mut info.subscribers
                        } else {
                            &mut info.publishers
                        }
                        .push(entry);
                    }
                } else if let Some((name, ty)) = service_of(topic, ty) {
                    // A server reads requests, a client writes them; an action is its send_goal service.
                    match name.strip_suffix("/_action/send_goal") {
                        Some(action) => {
                            let ty = ty.strip_suffix("_SendGoal").unwrap_or(&ty).to_string();
                            if reading {
                                &mut info.action_servers
                            } else {
                                &mut info.action_clients
                            }
                            .push((action.to_string(), ty));
                        }
                        None if !name.contains("/_action/") => {
                            if reading {
                                &mut info.service_servers
                            } else {
                                &mut info.service_clients
                            }
                            .push((name, ty));
                        }
                        None => {}
                    }
                }
            }
        }
        for list in [
            &mut info.subscribers,
            &mut info.publishers,
            &mut info.service_servers,
            &mut info.service_clients,
            &mut info.action_servers,
            &mut info.action_clients,
        ] {
            list.sort();
            list.dedup();
        }
        out.push(info);
    }
    out.sort_by(|a, b| a.name.cmp(&b.name));
    out.dedup_by(|a, b| a.name == b.name);
    Ok(out)
}

/// Every action the graph serves or calls (`(name, type)`, sorted), from the DDS endpoints of
/// its `send_goal` service.
pub fn actions(ctx: &ros2_client::Context) -> Vec<(String, String)> {
    let dp = ctx.domain_participant();
    let goal_service = |topic: &str, ty: &str| {
        let (name, ty) = service_of(topic, ty)?;
        let action = name.strip_suffix("/_action/send_goal")?;
        Some((
            action.to_string(),
            ty.strip_suffix("_SendGoal")?.to_string(),
        ))
    };
    let mut out: Vec<(String, String)> = dp
        .discovered_readers()
        .iter()
        .filter_map(|r| {
            goal_service(
                r.subscription_topic_data.topic_name(),
                r.subscription_topic_data.type_name(),
            )
        })
        .chain(dp.discovered_writers().iter().filter_map(|w| {
            goal_service(
                &w.publication_topic_data.topic_name,
                &w.publication_topic_data.type_name,
            )
        }))
        .collect();
    out.sort();
    out.dedup();
    out
}
