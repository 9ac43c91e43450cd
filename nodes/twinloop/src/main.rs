//! `twinloop`: one binary, one subcommand per node or tool. ROS arguments (`--ros-args ...`)
//! are split off before the subcommand's own flags are parsed, as ros2 run does.

mod action_cli;
mod bag_node;
mod collect;
mod dds;
mod ddsbench;
mod demo;
mod dump_observation;
mod eval;
mod launch;
mod param;
mod probe;
mod replay;
mod tfpub;
mod topic;

use clap::{Parser, Subcommand};
use twinloop_runtime::RosArgs;

#[derive(Parser)]
#[command(
    name = "twinloop",
    version,
    about = "ROS 2 nodes for deploying manipulation policies to a Franka Panda through a digital twin"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The position controller: target TCP poses -> IK -> safety filter -> JointTrajectory
    /// for franka_ros2's joint_trajectory_controller.
    Controller,
    /// Point-cloud fusion: N RGB-D cameras -> one colored PointCloud2 in panda_link0.
    Fusion(dds::fusion::FusionArgs),
    /// The digital twin: rapier Panda, articulated GAPart objects, three RGB-D cameras.
    Twin(dds::twin::TwinArgs),
    /// Record, play and inspect MCAP bags (like `ros2 bag`).
    Bag(bag_node::BagArgs),
    /// The policy runner: cloud + joint states + indicator -> TCP target and gripper opening.
    Policy(dds::policy::PolicyArgs),
    /// Inspect topics in the ROS 2 graph (like `ros2 topic`).
    #[command(subcommand)]
    Topic(topic::TopicCommand),
    /// Inspect nodes in the ROS 2 graph (like `ros2 node`).
    #[command(subcommand)]
    Node(topic::NodeCommand),
    /// List, get, set, dump and load nodes' parameters (like `ros2 param`).
    #[command(subcommand)]
    Param(param::ParamCommand),
    /// List services and their types, call one (like `ros2 service`).
    #[command(subcommand)]
    Service(topic::ServiceCommand),
    /// List actions, send a goal (like `ros2 action`).
    #[command(subcommand)]
    Action(action_cli::ActionCommand),
    /// A diagnostic node: relays every twinloop message type, serves and calls std_srvs
    /// services, and exposes typed parameters (the interop tests drive it from rclpy).
    Probe(probe::ProbeArgs),
    /// Large-message DDS benchmark peer: publishes or receives Images/PointCloud2 with
    /// checksums and reports delivery and latency (see tests/interop/large/).
    DdsBench(ddsbench::DdsBenchArgs),
    /// Publish one static transform on /tf_static (latched) until stopped.
    TfStatic(tfpub::TfStaticArgs),
    /// Start the nodes of a YAML launch description (like `ros2 launch`).
    Launch(launch::LaunchArgs),
    /// The closed loop in one command: sim launch, N open_drawer episodes, summary, MCAP bag.
    Demo(demo::DemoArgs),
    /// Closed-loop success rate of a policy through the real nodes (95 % Wilson interval).
    Eval(eval::EvalArgs),
    /// A bag through the fusion, policy and controller cores on bag time (deterministic).
    Replay(replay::ReplayArgs),
    /// Demonstrations and closed-loop evaluation in the twin core, for training a student.
    Collect(collect::CollectArgs),
    /// A policy package's input tensors, raw output and action for a synthetic observation, as
    /// JSON (to check another engine against tract on the same tensors).
    DumpObservation(dump_observation::DumpObservationArgs),
}

fn main() {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let (ros_args, rest) = match RosArgs::parse(argv) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    let cli = Cli::parse_from(std::iter::once("twinloop".to_string()).chain(rest));
    if let Err(e) = run_command(cli.command, ros_args) {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}

/// One subcommand (also what `twinloop launch --single-process` runs on a thread).
fn run_command(command: Command, ros_args: RosArgs) -> anyhow::Result<()> {
    match command {
        Command::Topic(cmd) => topic::run_topic(cmd, ros_args),
        Command::Node(cmd) => topic::run_node(cmd, ros_args),
        Command::Param(cmd) => param::run(cmd, ros_args),
        Command::Service(cmd) => topic::run_service(cmd, ros_args),
        Command::Action(cmd) => action_cli::run(cmd, ros_args),
        Command::Controller => dds::controller::run(ros_args),
        Command::Fusion(args) => dds::fusion::run(args, ros_args),
        Command::Twin(args) => dds::twin::run(args, ros_args),
        Command::Bag(args) => bag_node::run(args, ros_args),
        Command::Policy(args) => dds::policy::run(args, ros_args),
        Command::Probe(args) => probe::run(args, ros_args),
        Command::DdsBench(args) => ddsbench::run(args, ros_args),
        Command::TfStatic(args) => tfpub::run(args, ros_args),
        Command::Launch(args) => launch::run(args, ros_args),
        Command::Demo(args) => demo::run(args, ros_args),
        Command::Eval(args) => eval::run(args, ros_args),
        Command::Replay(args) => replay::run(args, ros_args),
        Command::Collect(args) => collect::run(args).map_err(anyhow::Error::msg),
        Command::DumpObservation(args) => dump_observation::run(args).map_err(anyhow::Error::msg),
    }
}
