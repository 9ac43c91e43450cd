//! `twinloop replay BAG [-o OUT]`: a recorded bag through the fusion, policy and controller
//! state machines (`twinloop_graph`), the same ones the live nodes run, in one thread without
//! DDS, in bag order, on bag time. This file only schedules: which machine gets which message
//! when, and when a recorded step or tick is repeated.
//!
//! The live nodes publish what each policy step read (`/policy/inputs`) and what each
//! controller tick consumed (`/controller/inputs`). When the bag holds those, each is repeated
//! on exactly those inputs once they are in (a record can be logged before a message it read:
//! two writers, no order between them), so the live targets and commands come out again bit
//! for bit. Without them (or with `--own-schedule`) the policy steps on its own clock as the
//! live node would on these messages, and the controller ticks at `rate_hz` on bag time (a
//! tick at T follows every message logged at or before T); the difference from the live
//! commands is reported. Fusion poses the self-filter's arm from the joint state at the
//! camera set's stamp, live and here, so live clouds are reproduced byte for byte.
//!
//! Produced, under the live topic names: the cloud, the policy's target and gripper target,
//! the arm commands and the gripper goals (`/controller/gripper_goal`). The bag's own messages on those topics are not inputs; they
//! are what the produced ones are compared with. With `-o` the output bag holds every other
//! input message unchanged (same log times) plus the produced ones.

mod report;
mod schedule;

use schedule::{Out, Replay, ARM_CMD, CLOUD, GRIP_CMD, GRIP_TARGET, PRODUCED, TARGET};

use anyhow::{bail, Context as _, Result};
use clap::{ArgAction, Args};
use std::collections::{BTreeMap, HashMap, VecDeque};
use std::path::PathBuf;
use twinloop_bag::{Bag, BagWriter, ReadFilter, WriterOptions};
use twinloop_graph::controller::{ControllerNode, ControllerNodeConfig};
use twinloop_graph::fusion::{FusionNode, FusionNodeConfig};
use twinloop_graph::interfaces as io;
use twinloop_graph::policy::{
    package_dir, policy_info, roles, PolicyNode, PolicyNodeConfig, Stepping,
};
use twinloop_msgs::*;
use twinloop_policy::PolicyRunner;
use twinloop_runtime::RosArgs;

/// The policy replayed when neither `--policy` nor the bag names one.
const DEFAULT_POLICY: &str = "policies/expert";

#[derive(Args)]
pub struct ReplayArgs {
    /// The recorded bag (a bag directory or MCAP file): cameras (color, aligned depth, camera_info), /tf_static (/tf),
    /// /joint_states, and for the expert /twin/task, /twin/gaparts, /twin/object_joint_states.
    pub bag: PathBuf,
    /// Write the input messages and the produced ones to this bag.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Policy package directory [default: the one the bag's `/policy/info` names (the live
    /// policy's), else policies/expert].
    #[arg(long)]
    pub policy: Option<String>,
    /// Fusion's self-filter [default: as the policy's manifest asks (`robot` on its points
    /// input), else on, as in sim.yaml and twin.yaml].
    #[arg(long, action = ArgAction::Set)]
    pub self_filter: Option<bool>,
    /// The policy's max_delay_s (log time minus the triggering stamp); 0: off. Not applied to
    /// recorded steps (the live policy published those).
    #[arg(long, default_value_t = 1.0)]
    pub max_delay_s: f64,
    /// Controller parameters as JSON, named as the node's (e.g. `{"rate_hz": 100}`).
    #[arg(long, default_value = "{}")]
    pub controller: String,
    /// Exit 1 unless the produced commands (and targets) equal those recorded in the bag byte
    /// for byte, in order.
    #[arg(long)]
    pub expect_recorded: bool,
    /// Step the policy on its own clock and tick the controller at `rate_hz` on bag time, even
    /// when the bag holds the live nodes' records (`/policy/inputs`, `/controller/inputs`).
    #[arg(long)]
    pub own_schedule: bool,
}

/// Whether the bag has `topic` with type `T` (a record of an older twinloop is not used).
fn has_topic<T: RosMessage>(reader: &Bag, topic: &str) -> bool {
    match reader.topics().find(|t| t.topic == topic) {
        Some(t) if t.type_name == T::TYPE_NAME => true,
        Some(t) => {
            println!(
                "note: the bag's {topic} is a {} (an older twinloop's), not a {}: not used",
                t.type_name,
                T::TYPE_NAME
            );
            false
        }
        None => false,
    }
}

pub fn run(args: ReplayArgs, _ros: RosArgs) -> Result<()> {
    let reader = Bag::open(&args.bag).with_context(|| format!("opening {}", args.bag.display()))?;
    let ccfg: twinloop_robot::ControllerConfig = serde_json::from_str(&args.controller)
        .context("--controller: controller parameters as JSON")?;
    let controller = ControllerNode::new(&ControllerNodeConfig {
        core: ccfg.clone(),
        ..Default::default()
    })
    .map_err(anyhow::Error::msg)
    .context("controller config")?;
    let recorded_policy = match report::recorded_policy(&reader) {
        Ok(info) => info,
        Err(e) if args.policy.is_some() => {
            println!("policy: {e:#} (ignored: --policy given)");
            None
        }
        Err(e) => return Err(e.context("pass --policy")),
    };
    let package = args
        .policy
        .clone()
        .or_else(|| recorded_policy.as_ref().map(|i| i.package.clone()))
        .unwrap_or_else(|| DEFAULT_POLICY.into());
    let dir = package_dir(&package);
    let runner = PolicyRunner::load(&dir)
        .map_err(|e| anyhow::anyhow!("{e}"))
        .with_context(|| match (&args.policy, &recorded_policy) {
            (None, Some(_)) => format!(
                "policy package {} (the bag's /policy/info names it; pass --policy)",
                dir.display()
            ),
            _ => format!("policy package {}", dir.display()),
        })?;
    let info = policy_info(&package, &dir, runner.manifest()).map_err(anyhow::Error::msg)?;
    println!("{}", report::policy_line(&info, recorded_policy.as_ref()));
    let self_filter = args
        .self_filter
        .or(runner.manifest().self_filter())
        .unwrap_or(true);
    let (_, reads_points) = roles(runner.manifest());
    let step_records =
        !args.own_schedule && has_topic::<PolicyStepInputs>(&reader, &io::POLICY_INPUTS.absolute());
    let tick_records = !args.own_schedule
        && has_topic::<ControllerTickInputs>(&reader, &io::CONTROLLER_INPUTS.absolute());
    let (t0, t1) = reader.time_bounds_ns();
    let pcfg = PolicyNodeConfig {
        policy: package.clone(),
        max_delay_s: args.max_delay_s,
        joint_prefix: ccfg.joint_prefix.clone(),
        ..Default::default()
    };
    let stepping = if step_records {
        Stepping::Recorded
    } else {
        Stepping::Live
    };
    let fusion = FusionNode::new(
        FusionNodeConfig {
            self_filter,
            ..Default::default()
        },
        t0 as i64,
    )
    .map_err(anyhow::Error::msg)?;
    let mut st = Replay {
        fusion,
        policy: PolicyNode::new(runner, &pcfg, stepping, t0 as i64),
        controller,
        step_records,
        tick_records,
        pending_steps: VecDeque::new(),
        pending_ticks: VecDeque::new(),
        last_step_record_ns: None,
        last_tick_record_ns: None,
        targets: BTreeMap::new(),
        period_ns: ((1e9 / ccfg.rate_hz).round() as i64).max(1),
        next_tick_ns: None,
        problems: BTreeMap::new(),
        ticks: 0,
        steps: 0,
    };
    if !reads_points {
        println!("note: the policy does not read the cloud; fusion runs for the comparison only");
    }

    let mut out = Out {
        writer: None,
        handles: HashMap::new(),
        produced: BTreeMap::new(),
    };
    if let Some(p) = &args.output {
        let mut w = BagWriter::create_bag(p, WriterOptions::default())
            .with_context(|| format!("creating {}", p.display()))?;
        for t in reader
            .topics()
            .filter(|t| !PRODUCED.contains(&t.topic.as_str()))
        {
            let h = w.add_topic_with_qos_yaml(
                &t.topic,
                &t.type_name,
                &t.schema_text,
                t.qos_yaml.clone(),
            )?;
            out.handles.insert(t.topic.clone(), h);
        }
        out.writer = Some(w);
    }
    let mut recorded: BTreeMap<String, report::Stream> = BTreeMap::new();
    let (mut n_in, mut last) = (0u64, t0 as i64);
    for m in reader.messages(&ReadFilter::default())? {
        let m = m?;
        if PRODUCED.contains(&&*m.topic) {
            recorded
                .entry(m.topic.to_string())
                .or_default()
                .push((m.log_time_ns, m.data));
            continue;
        }
        n_in += 1;
        let now = m.log_time_ns as i64;
        if !st.tick_records {
            st.tick_until(now, &mut out)?;
        }
        if let (Some(w), Some(h)) = (out.writer.as_mut(), out.handles.get(&*m.topic)) {
            w.write(*h, m.log_time_ns, m.publish_time_ns, &m.data)?;
        }
        st.on_message(&m, now, &mut out)
            .with_context(|| format!("decoding a message of {}", m.topic))?;
        last = now;
    }
    let mut policy_out = vec![];
    st.run_recorded_steps(last, true, &mut policy_out);
    st.policy_outputs(policy_out, last, &mut out)?;
    if st.tick_records {
        st.run_recorded_ticks(last, true, &mut out)?;
    } else {
        st.tick_until(last + 1, &mut out)?;
    }
    if let Some(w) = out.writer.take() {
        w.finish()?;
    }

    println!(
        "replay: {n_in} input messages over {:.2} s of bag time; {} policy steps, {} controller ticks",
        t1.saturating_sub(t0) as f64 * 1e-9,
        st.steps,
        st.ticks
    );
    for (k, n) in &st.problems {
        println!("  skipped or held: {k}: {n}");
    }
    let empty = vec![];
    let mismatch: Vec<String> = PRODUCED
        .iter()
        .filter_map(|topic| {
            let produced = out.produced.get(topic).unwrap_or(&empty);
            let by_stamp = [CLOUD, TARGET, ARM_CMD].contains(topic);
            let last_record = match *topic {
                ARM_CMD | GRIP_CMD => st.last_tick_record_ns,
                TARGET | GRIP_TARGET => st.last_step_record_ns,
                _ => None,
            };
            report::compare(topic, produced, recorded.get(*topic), by_stamp, last_record).err()
        })
        .collect();
    if args.expect_recorded && !mismatch.is_empty() {
        bail!(
            "the produced messages are not the recorded ones: {}",
            mismatch.join(", ")
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn info(package: &str) -> PolicyInfo {
        let dir = package_dir(package);
        let m = PolicyRunner::load(&dir).unwrap().manifest().clone();
        policy_info(package, &dir, &m).unwrap()
    }

    #[test]
    fn produced_topics_are_the_live_names() {
        assert_eq!(GRIP_CMD, io::CONTROLLER_GRIPPER_GOAL.absolute());
        assert!(PRODUCED.iter().all(|t| t.starts_with('/')));
    }

    #[test]
    fn the_bag_says_which_policy_ran_and_replay_checks_it() {
        let (expert, student) = (info("policies/expert"), info("policies/student"));
        assert_eq!((&*expert.kind, &*student.kind), ("expert", "onnx"));
        assert_ne!(expert.digest, student.digest);
        let path =
            std::env::temp_dir().join(format!("twinloop_policy_info_{}.mcap", std::process::id()));
        let mut w = BagWriter::create(&path, WriterOptions::default()).unwrap();
        let schema = twinloop_msgs::schema::ros2msg_schema(PolicyInfo::TYPE_NAME).unwrap();
        let h = w
            .add_topic(
                &io::POLICY_INFO.absolute(),
                PolicyInfo::TYPE_NAME,
                &schema,
                &[],
            )
            .unwrap();
        w.write(h, 1, 1, &to_cdr(&student).unwrap()).unwrap();
        w.finish().unwrap();
        let recorded = report::recorded_policy(&Bag::open(&path).unwrap()).unwrap();
        std::fs::remove_file(&path).unwrap();
        assert_eq!(recorded.as_ref(), Some(&student));
        assert!(report::policy_line(&student, recorded.as_ref())
            .contains("the one the bag's /policy/info says ran"));
        assert!(report::policy_line(&expert, recorded.as_ref()).contains("NOT the one that ran"));
        assert!(report::policy_line(&expert, None).contains("does not say which policy ran"));
    }
}
