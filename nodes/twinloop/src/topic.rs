//! `twinloop topic list|echo|hz` and `twinloop node list`: what `ros2 topic` and `ros2 node`
//! give a user, since the ros2 CLI is not installable from PyPI.

use anyhow::{bail, Context as _, Result};
use clap::{Args, Subcommand};
use std::time::{Duration, Instant};
use twinloop_msgs::dynamic::{self, Definitions};
use twinloop_runtime::graph::{self, TopicInfo};
use twinloop_runtime::raw::RawSubscription;
use twinloop_runtime::{RosArgs, RosNode};

#[derive(Subcommand)]
pub enum TopicCommand {
    /// List topics (`-t`: with types).
    List {
        #[arg(short = 't', long = "show-types")]
        show_types: bool,
        #[command(flatten)]
        discovery: Discovery,
    },
    /// Print messages as YAML, in ros2 topic echo's layout.
    Echo {
        topic: String,
        /// Print one message and exit.
        #[arg(long)]
        once: bool,
        /// Stop after this many messages.
        #[arg(long)]
        count: Option<usize>,
        /// Cut arrays and strings longer than this (ros2's default is 128).
        #[arg(long, default_value_t = 128)]
        truncate_length: usize,
        /// Print arrays in full.
        #[arg(long)]
        full_length: bool,
        #[command(flatten)]
        discovery: Discovery,
    },
    /// Print the publishing rate.
    Hz {
        topic: String,
        /// Rate over the last N messages.
        #[arg(long, default_value_t = 10_000)]
        window: usize,
        /// Exit after this many seconds (default: until Ctrl-C).
        #[arg(long)]
        duration: Option<f64>,
        #[command(flatten)]
        discovery: Discovery,
    },
}

#[derive(Subcommand)]
pub enum NodeCommand {
    /// List node names.
    List {
        #[command(flatten)]
        discovery: Discovery,
    },
}

#[derive(Args, Clone, Copy)]
pub struct Discovery {
    /// Seconds to wait for discovery before answering.
    #[arg(long = "spin-time", default_value_t = 3.0)]
    spin_time_s: f64,
}

fn cli_node(args: RosArgs) -> Result<RosNode<()>> {
    let name = format!("_twinloop_cli_{}", std::process::id());
    Ok(RosNode::new(&name, args, ())?)
}

/// Waits for discovery, returning early once `done` holds.
fn discover(
    node: &RosNode<()>,
    d: Discovery,
    done: impl Fn(&[TopicInfo]) -> bool,
) -> Vec<TopicInfo> {
    let ctx = twinloop_runtime::shared_context().ok();
    let deadline = Instant::now() + Duration::from_secs_f64(d.spin_time_s.max(0.0));
    loop {
        let topics = ctx.as_ref().map(graph::topics).unwrap_or_default();
        if done(&topics) || Instant::now() >= deadline || !node.ok() {
            return topics;
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

pub fn run_topic(cmd: TopicCommand, args: RosArgs) -> Result<()> {
    let node = cli_node(args)?;
    match cmd {
        TopicCommand::List {
            show_types,
            discovery,
        } => {
            for t in discover(&node, discovery, |_| false) {
                if show_types {
                    println!("{} [{}]", t.name, t.types.join(", "));
                } else {
                    println!("{}", t.name);
                }
            }
            Ok(())
        }
        TopicCommand::Echo {
            topic,
            once,
            count,
            truncate_length,
            full_length,
            discovery,
        } => {
            let topic = node.resolve(&topic);
            let (ty, sub) = subscribe(&node, &topic, discovery)?;
            let defs = Definitions::builtin();
            if !defs.contains(&ty) {
                bail!("topic {topic} has type {ty}, which twinloop has no definition for; cannot echo it");
            }
            let limit = if once { Some(1) } else { count };
            let truncate = (!full_length).then_some(truncate_length);
            let mut printed = 0;
            while node.ok() && limit.is_none_or(|l| printed < l) {
                match sub.take()? {
                    Some(msg) => {
                        match dynamic::decode(&defs, &ty, &msg.payload) {
                            Ok(v) => {
                                println!("{}---", twinloop_msgs::yaml::to_echo_yaml(&v, truncate))
                            }
                            Err(e) => eprintln!(
                                "cannot decode a {ty} message ({} bytes): {e}",
                                msg.payload.len()
                            ),
                        }
                        printed += 1;
                    }
                    None => std::thread::sleep(Duration::from_millis(2)),
                }
            }
            Ok(())
        }
        TopicCommand::Hz {
            topic,
            window,
            duration,
            discovery,
        } => {
            let topic = node.resolve(&topic);
            let (_, sub) = subscribe(&node, &topic, discovery)?;
            let start = Instant::now();
            let mut stamps: std::collections::VecDeque<Instant> = Default::default();
            let mut last_print = Instant::now();
            while node.ok() && duration.is_none_or(|d| start.elapsed().as_secs_f64() < d) {
                while sub.take()?.is_some() {
                    stamps.push_back(Instant::now());
                    if stamps.len() > window + 1 {
                        stamps.pop_front();
                    }
                }
                if last_print.elapsed() >= Duration::from_secs(1) {
                    last_print = Instant::now();
                    print_rate(&stamps);
                }
                std::thread::sleep(Duration::from_millis(1));
            }
            Ok(())
        }
    }
}

fn print_rate(stamps: &std::collections::VecDeque<Instant>) {
    if stamps.len() < 2 {
        println!("no new messages");
        return;
    }
    let gaps: Vec<f64> = stamps
        .iter()
        .zip(stamps.iter().skip(1))
        .map(|(a, b)| (*b - *a).as_secs_f64())
        .collect();
    let n = gaps.len() as f64;
    let mean = gaps.iter().sum::<f64>() / n;
    let std = (gaps.iter().map(|g| (g - mean).powi(2)).sum::<f64>() / n).sqrt();
    let min = gaps.iter().cloned().fold(f64::INFINITY, f64::min);
    let max = gaps.iter().cloned().fold(0.0, f64::max);
    println!(
        "average rate: {:.3}\n\tmin: {min:.3}s max: {max:.3}s std dev: {std:.5}s window: {}",
        1.0 / mean,
        gaps.len() + 1
    );
}

/// Waits for a publisher of `topic`, then subscribes to it raw with a QoS its publishers are
/// compatible with: the topic's type and the subscription.
fn subscribe(node: &RosNode<()>, topic: &str, d: Discovery) -> Result<(String, RawSubscription)> {
    let info = wait_for_publisher(node, topic, d)?;
    let ty = info.types.first().cloned().context("topic has no type")?;
    let sub = RawSubscription::new(
        &twinloop_runtime::shared_context()?,
        topic,
        &ty,
        &info.compatible_qos(),
    )?;
    Ok((ty, sub))
}

fn wait_for_publisher(node: &RosNode<()>, topic: &str, d: Discovery) -> Result<TopicInfo> {
    // Echo waits for a publisher as long as it takes (like ros2 echo); spin_time bounds only
    // how long to look for the type before saying why we are still waiting.
    let mut warned = false;
    loop {
        let found = discover(node, d, |ts| {
            ts.iter()
                .any(|t| t.name == topic && !t.publishers.is_empty())
        });
        if let Some(t) = found
            .into_iter()
            .find(|t| t.name == topic && !t.publishers.is_empty())
        {
            return Ok(t);
        }
        if !node.ok() {
            bail!("interrupted before a publisher of {topic} appeared");
        }
        if !warned {
            eprintln!("waiting for a publisher on {topic} ...");
            warned = true;
        }
    }
}

pub fn run_node(cmd: NodeCommand, args: RosArgs) -> Result<()> {
    let NodeCommand::List { discovery } = cmd;
    let node = cli_node(args)?;
    let me = node.fully_qualified_name();
    let wait = Duration::from_secs_f64(discovery.spin_time_s.max(0.0));
    let names = graph::node_names(&twinloop_runtime::shared_context()?, wait, || node.ok())?;
    for n in names.into_iter().filter(|n| *n != me) {
        println!("{n}");
    }
    Ok(())
}
