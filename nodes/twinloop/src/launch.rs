//! `twinloop launch FILE [NAME:=VALUE ...]`: starts the nodes a launch description lists (launch_ros's
//! YAML format, `launch:` at the top, or twinloop's own `nodes:` layout),
//! each as a child process of this same binary (or a foreign program), with its name,
//! namespace, parameters and remaps as `--ros-args`; prefixes their output with the node's
//! name, restarts them by policy and stops them all on Ctrl-C / SIGTERM (SIGINT to each, then
//! SIGTERM and SIGKILL after the grace). `--single-process` runs twinloop nodes as threads.

mod ros_yaml;
pub mod run;
pub mod spec;
pub mod supervise;

use anyhow::{Context as _, Result};
use clap::Args;
use std::path::PathBuf;
use twinloop_runtime::RosArgs;

pub use spec::{ProcessMode, Program};

#[derive(Args)]
pub struct LaunchArgs {
    /// The launch description: launch_ros YAML (e.g. assets/launch/sim.yaml) or twinloop's
    /// `nodes:` layout.
    file: PathBuf,
    /// Launch arguments `NAME:=VALUE`, replacing the defaults of the file's `arg`s.
    #[arg(value_name = "NAME:=VALUE")]
    overrides: Vec<String>,
    /// Run twinloop nodes as threads of this process (foreign programs and nodes with their
    /// own `env` still get a process).
    #[arg(long)]
    single_process: bool,
    /// Print each node's command line and exit.
    #[arg(long)]
    print: bool,
}

/// Runs one twinloop node (its subcommand words and arguments) on the calling thread.
pub fn run_in_thread(argv: Vec<String>) -> Result<()> {
    let (ros_args, rest) = RosArgs::parse(argv)?;
    let cli = <crate::Cli as clap::Parser>::try_parse_from(
        std::iter::once("twinloop".to_string()).chain(rest),
    )?;
    crate::run_command(cli.command, ros_args)
}

/// The command line of one node, as a shell would show it.
pub fn command_line(node: &spec::NodeSpec, exe: &std::path::Path) -> String {
    let words: Vec<String> = match &node.program {
        Program::Twinloop(w) => std::iter::once(exe.display().to_string())
            .chain(w.iter().cloned())
            .collect(),
        Program::Exec(w) => w.clone(),
    };
    let quote = |s: &String| {
        if !s.is_empty()
            && s.chars()
                .all(|c| c.is_ascii_alphanumeric() || "-_./:=,@%+".contains(c))
        {
            s.clone()
        } else {
            format!("'{}'", s.replace('\'', r"'\''"))
        }
    };
    words
        .iter()
        .chain(&node.args)
        .map(quote)
        .collect::<Vec<_>>()
        .join(" ")
}

pub fn current_exe() -> Result<PathBuf> {
    std::env::current_exe().context("locating the twinloop binary")
}

pub fn run(args: LaunchArgs, _ros_args: RosArgs) -> Result<()> {
    let overrides = spec::parse_overrides(&args.overrides)?;
    let spec = spec::load(&args.file, &overrides)?;
    let exe = current_exe()?;
    let mode = if args.single_process {
        ProcessMode::Single
    } else {
        spec.process
    };
    if args.print {
        for n in &spec.nodes {
            let how = if run::needs_process(n, mode) {
                "process"
            } else {
                "thread"
            };
            println!("{} ({how}): {}", n.name, command_line(n, &exe));
        }
        return Ok(());
    }
    let stop = run::stop_on_signals();
    eprintln!(
        "[launch] {}: {} node(s){}{}",
        spec.path.display(),
        spec.nodes.len(),
        if mode == ProcessMode::Single {
            ", single process"
        } else {
            ""
        },
        if spec.description.is_empty() {
            String::new()
        } else {
            format!(" — {}", spec.description)
        }
    );
    let opts = run::RunOptions {
        exe,
        sink: run::console_sink(),
        mode,
    };
    let code = run::run(&spec, &opts, stop);
    eprintln!("[launch] done (exit code {code})");
    if code != 0 {
        std::process::exit(code);
    }
    Ok(())
}
