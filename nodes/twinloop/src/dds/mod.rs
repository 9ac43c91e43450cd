//! The DDS adapters: each node's state machine (`twinloop_graph`) behind its subscriptions,
//! publishers and services. An adapter takes what arrived, hands it to the machine with the
//! time, and publishes what comes out; the behaviour is all in the machine.

pub mod action;
pub mod controller;
pub mod fusion;
pub mod policy;
pub mod twin;

use ros2_client::qos::{Durability, History};
use ros2_client::QosProfile;
use std::time::Duration;
use twinloop_graph::interfaces::{Role, Topic};
use twinloop_graph::{Level, Log};
use twinloop_msgs::RosMessage;
use twinloop_runtime::{
    qos, LogLevel, Logger, NodeConfig, Publisher, RosNode, RuntimeError, Subscription,
};

/// How often one kind of log line may repeat.
pub const LOG_EVERY: Duration = Duration::from_secs(2);

fn depth(q: QosProfile, depth: usize) -> QosProfile {
    q.history(History::KeepLast { depth })
}

/// The publisher's QoS for a role (see [`Role`]).
pub fn publisher_qos(role: Role) -> QosProfile {
    match role {
        Role::Sensor => qos::reliable_stream(),
        Role::State | Role::Command | Role::Tf | Role::Snapshot => qos::command(),
        Role::Latched => qos::latched(),
        Role::TfStatic => depth(qos::latched(), 100),
        Role::Journal => depth(qos::latched(), 200),
        Role::Report => qos::reliable(),
        Role::Clock => qos::clock(),
    }
}

/// The subscriber's QoS for a role (see [`Role`]).
pub fn subscriber_qos(role: Role) -> QosProfile {
    match role {
        Role::Sensor => qos::sensor(),
        Role::State => qos::state_subscription(),
        Role::Command | Role::Report => qos::reliable(),
        Role::Latched => qos::latched(),
        Role::Tf => depth(qos::reliable(), 100),
        Role::TfStatic => depth(qos::latched(), 100),
        Role::Journal => depth(qos::reliable(), 200).durability(Durability::TransientLocal),
        Role::Snapshot => depth(qos::reliable(), 50),
        Role::Clock => qos::clock(),
    }
}

/// A subscription to a registry topic (under `name`, its default or a parameter's value).
pub fn subscribe<C: NodeConfig, T: RosMessage>(
    node: &mut RosNode<C>,
    topic: &Topic<T>,
    name: &str,
) -> Result<Subscription<T>, RuntimeError> {
    node.subscription::<T>(name, subscriber_qos(topic.role))
}

/// A publisher on a registry topic (under `name`, its default or a parameter's value).
pub fn advertise<C: NodeConfig, T: RosMessage>(
    node: &mut RosNode<C>,
    topic: &Topic<T>,
    name: &str,
) -> Result<Publisher<T>, RuntimeError> {
    node.publisher::<T>(name, publisher_qos(topic.role))
}

/// Prints a machine's log line: state changes always, the rest at most once per `every` per
/// key.
pub fn emit(logger: &Logger, log: &Log, every: Duration) {
    let level = match log.level {
        Level::Debug => LogLevel::Debug,
        Level::Info => LogLevel::Info,
        Level::Warn => LogLevel::Warn,
        Level::Error => LogLevel::Error,
    };
    if log.always {
        logger.log(level, &log.text);
    } else {
        logger.throttled(&log.key, every, level, &log.text);
    }
}

/// Everything a subscription holds now, oldest first.
pub fn drain<T: RosMessage>(sub: &Subscription<T>) -> impl Iterator<Item = T> + '_ {
    std::iter::from_fn(move || match sub.take() {
        Ok(Some((m, _))) => Some(m),
        _ => None,
    })
}

/// Publishes, ignoring a failure: a topic no one reads, or a reader too slow for a
/// non-blocking reliable write, must not stop a node (its readers judge staleness).
pub fn send<T: RosMessage>(publisher: &Publisher<T>, msg: T) {
    let _ = publisher.publish(msg);
}
