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
