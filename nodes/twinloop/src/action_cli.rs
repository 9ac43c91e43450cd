//! `twinloop action list|info|send_goal`: ros2 action's verbs and output, e.g. a goal to
//! franka_gripper's `~/move` or a joint_trajectory_controller's `~/follow_joint_trajectory`
//! without a ROS install. Goals, feedback and results of any action whose definition twinloop
//! knows go through ros2-client's action client as raw CDR (`RawBody`).

use crate::topic::RawBody;
use anyhow::{bail, Context as _, Result};
use clap::Subcommand;
use std::time::{Duration, Instant};
use twinloop_msgs::dynamic::{self, Definitions};
use twinloop_runtime::graph;
use twinloop_runtime::{RosArgs, RosNode};

#[derive(Subcommand)]
pub enum ActionCommand {
    /// List actions (`-t`: with types).
    List {
        #[arg(short = 't', long = "show-types")]
        show_types: bool,
        #[arg(short = 'c', long = "count-actions")]
        count_actions: bool,
        /// Seconds to wait for discovery.
        #[arg(long = "spin-time", default_value_t = 3.0)]
        spin_time_s: f64,
    },
    /// Print an action's clients and servers.
    Info {
        action_name: String,
        #[arg(short = 't', long = "show-types")]
        show_types: bool,
        #[arg(short = 'c', long)]
        count: bool,
        #[arg(long = "spin-time", default_value_t = 3.0)]
        spin_time_s: f64,
    },
    /// Send a goal whose fields are given in YAML, print the result (`-f`: and the feedback).
    #[command(name = "send_goal")]
    SendGoal {
        action_name: String,
        action_type: String,
        #[arg(default_value = "{}")]
        goal: String,
        #[arg(short = 'f', long)]
        feedback: bool,
        /// Seconds to wait for the server, and then for the result (0: no limit).
        #[arg(long, default_value_t = 0.0)]
        timeout: f64,
    },
}

/// An action, its type, the nodes that serve it and those that call it.
type ActionNodes = (String, String, Vec<String>, Vec<String>);
/// `(node, type)` pairs, as `action info -t` prints them.
type Typed = Vec<(String, String)>;

/// Every action the graph's nodes serve or call.
fn actions(node: &RosNode<()>, wait_s: f64) -> Result<Vec<ActionNodes>> {
    let ctx = twinloop_runtime::shared_context()?;
    let me = node.fully_qualified_name();
    let infos = graph::node_infos(&ctx, Duration::from_secs_f64(wait_s.max(0.0)), || node.ok())?;
    let mut out: Vec<ActionNodes> = vec![];
    for info in infos.iter().filter(|i| i.name != me) {
        for (serving, list) in [(true, &info.action_servers), (false, &info.action_clients)] {
            for (name, ty) in list {
                let i = match out.iter().position(|(n, t, _, _)| n == name && t == ty) {
                    Some(i) => i,
                    None => {
                        out.push((name.clone(), ty.clone(), vec![], vec![]));
                        out.len() - 1
                    }
                };
                if serving {
                    &mut out[i].2
                } else {
                    &mut out[i].3
                }
                .push(info.name.clone());
            }
        }
    }
    out.sort();
    Ok(out)
}

/// rosidl_runtime_py's message_to_yaml, as ros2 action prints goals, feedback and results.
fn message_yaml(v: &dynamic::Value) -> String {
    twinloop_msgs::yaml::to_echo_yaml(v, None)
}

const STATUS: [&str; 7] = [
    "UNKNOWN",
    "ACCEPTED",
    "EXECUTING",
    "CANCELING",
    "SUCCEEDED",
    "CANCELED",
    "ABORTED",
];

pub fn run(cmd: ActionCommand, args: RosArgs) -> Result<()> {
    let name = format!("_twinloop_action_{}", std::process::id());
    let mut node: RosNode<()> = RosNode::new(&name, args, ())?;
    match cmd {
        ActionCommand::List {
            show_types,
            count_actions,
            spin_time_s,
        } => {
            let ctx = twinloop_runtime::shared_context()?;
            std::thread::sleep(Duration::from_secs_f64(spin_time_s.max(0.0)));
            let found = graph::actions(&ctx);
            if count_actions {
                println!("{}", found.len());
            }
            for (name, ty) in found.iter().filter(|_| !count_actions) {
                if show_types {
                    println!("{name} [{ty}]");
                } else {
                    println!("{name}");
                }
            }
            Ok(())
        }
        ActionCommand::Info {
            action_name,
            show_types,
            count,
            spin_time_s,
        } => {
            let want = node.resolve(&action_name);
            // Looks until a node lists the action (a busy peer's discovery info can take
            // seconds) or spin-time runs out, at least 10 s.
            let until = Instant::now() + Duration::from_secs_f64(spin_time_s.max(10.0));
            let found: Vec<_> = loop {
                let found: Vec<_> = actions(&node, 1.0)?
                    .into_iter()
                    .filter(|a| a.0 == want)
                    .collect();
                if !found.is_empty() || Instant::now() >= until || !node.ok() {
                    break found;
                }
            };
            let (clients, servers): (Typed, Typed) = (
                found
                    .iter()
                    .flat_map(|a| a.3.iter().map(|n| (n.clone(), a.1.clone())))
                    .collect(),
                found
                    .iter()
                    .flat_map(|a| a.2.iter().map(|n| (n.clone(), a.1.clone())))
                    .collect(),
            );
            println!("Action: {want}");
            for (title, list) in [("Action clients", &clients), ("Action servers", &servers)] {
                println!("{title}: {}", list.len());
                for (n, ty) in list.iter().filter(|_| !count) {
                    if show_types {
                        println!("    {n} [{ty}]");
                    } else {
                        println!("    {n}");
                    }
                }
            }
            Ok(())
        }
        ActionCommand::SendGoal {
            action_name,
            action_type,
            goal,
            feedback,
            timeout,
        } => send_goal(
            &mut node,
            &action_name,
            &action_type,
            &goal,
            feedback,
            timeout,
        ),
    }
}

fn send_goal(
    node: &mut RosNode<()>,
    action: &str,
    ty: &str,
    goal: &str,
    show_feedback: bool,
    timeout_s: f64,
) -> Result<()> {
    let parts: Vec<&str> = ty.split('/').collect();
    let (pkg, short) = match parts.as_slice() {
        [pkg, "action", t] | [pkg, t] => (*pkg, *t),
        _ => bail!("The passed action type is invalid: {ty} (want pkg/action/Type)"),
    };
    let full = |part: &str| format!("{pkg}/action/{short}_{part}");
    let defs = Definitions::builtin();
    if ["Goal", "Result", "Feedback"]
        .iter()
        .any(|p| !defs.contains(&full(p)))
    {
        bail!("twinloop has no definition of {pkg}/action/{short}; it sends control_msgs and franka_msgs goals");
    }
    let yaml: serde_yaml::Value = serde_yaml::from_str(goal).context("the goal is not YAML")?;
    let goal_value =
        dynamic::from_yaml(&defs, &full("Goal"), &yaml, 0).context("Failed to populate field")?;
    let body =
        dynamic::encode(&defs, &full("Goal"), &goal_value).context("Failed to populate field")?;
    let name = node.resolve(action);
    let n = ros2_client::Name::parse(&name)
        .map_err(|e| anyhow::anyhow!("bad action name {name}: {e:?}"))?;
    let q = twinloop_runtime::qos::services();
    let policies = ros2_client::action::ActionClientQosPolicies {
        goal_service: q.clone(),
        result_service: q.clone(),
        cancel_service: q.clone(),
        feedback_subscription: twinloop_runtime::qos::reliable(),
        status_subscription: twinloop_runtime::qos::action_status(),
    };
    let client = node
        .ros_node()
        .create_action_client::<RawBody, RawBody, RawBody>(
            ros2_client::ServiceMapping::Enhanced,
            &n,
            &ros2_client::ActionTypeName::new(pkg, short),
            policies,
        )
        .map_err(|e| anyhow::anyhow!("action client for {name}: {e:?}"))?;
    let limit = (timeout_s > 0.0).then(|| Duration::from_secs_f64(timeout_s));
    let started = Instant::now();
    let late = |what: &str| -> Result<()> {
        match limit {
            Some(l) if started.elapsed() > l => bail!("{what} within {timeout_s} s"),
            _ => Ok(()),
        }
    };
    println!("Waiting for an action server to become available...");
    let ctx = twinloop_runtime::shared_context()?;
    let request_topic = format!("rq{name}/_action/send_goalRequest");
    while !ctx
        .domain_participant()
        .discovered_readers()
        .iter()
        .any(|r| *r.subscription_topic_data.topic_name() == request_topic)
    {
        late("no action server")?;
        if !node.ok() {
            return Ok(());
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    // The server's request reader is known; give the match both ways a moment (a goal written
    // before the server matched this client would be lost).
    std::thread::sleep(Duration::from_millis(500));
    println!("Sending goal:\n     {}", message_yaml(&goal_value));
    let (req, goal_id) = client
        .send_goal(RawBody(body[4..].to_vec()))
        .map_err(|e| anyhow::anyhow!("sending the goal: {e:?}"))?;
    let accepted = loop {
        late("no answer to the goal")?;
        if !node.ok() {
            return Ok(());
        }
        if let Ok(Some(r)) = client.receive_goal_response(req) {
            break r.accepted;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    if !accepted {
        println!("Goal was rejected.");
        return Ok(());
    }
    let id_hex: String = goal_id
        .uuid
        .as_bytes()
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    println!("Goal accepted with ID: {id_hex}\n");
    let result_req = client
        .request_result(goal_id)
        .map_err(|e| anyhow::anyhow!("asking for the result: {e:?}"))?;
    // The result follows the int8 status in its response: decoded as one struct so its fields
    // align as on the wire.
    let mut defs = defs;
    let wrapper = "twinloop_cli/msg/ActionResult";
    defs = defs.with(
        wrapper,
        &format!("int8 status\n{} result\n", full("Result")),
    );
    loop {
        late("no result")?;
        if !node.ok() {
            return Ok(());
        }
        if show_feedback {
            while let Ok(Some(RawBody(bytes))) = client.receive_feedback(goal_id) {
                // The feedback follows the 16-byte goal id: aligned as from the start.
                let mut payload = twinloop_msgs::cdr::CDR_LE_HEADER.to_vec();
                payload.extend_from_slice(&bytes);
                if let Ok(v) = dynamic::decode(&defs, &full("Feedback"), &payload) {
                    println!("Feedback:\n    {}", message_yaml(&v));
                }
            }
        }
        if let Ok(Some((status, RawBody(bytes)))) = client.receive_result(result_req) {
            let code = status as i8;
            let mut payload = twinloop_msgs::cdr::CDR_LE_HEADER.to_vec();
            payload.push(code as u8);
            payload.extend_from_slice(&bytes);
            let v =
                dynamic::decode(&defs, wrapper, &payload).context("the result does not decode")?;
            let result = match &v {
                dynamic::Value::Struct(f) => f
                    .iter()
                    .find(|(n, _)| n == "result")
                    .map(|(_, r)| r.clone()),
                _ => None,
            };
            println!(
                "Result:\n    {}",
                result.as_ref().map_or(String::new(), message_yaml)
            );
            println!(
                "Goal finished with status: {}",
                STATUS.get(code as usize).copied().unwrap_or("UNKNOWN")
            );
            return Ok(());
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}
