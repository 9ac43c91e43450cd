//! Carries out the supervisor's actions: child processes (own process group, killed with the
//! launcher if it dies, output forwarded line by line with the node's name) or, in single-process
//! mode, twinloop nodes as threads of this process.

use super::spec::{LaunchSpec, NodeSpec, ProcessMode, Program};
use super::supervise::{Action, Backoff, Exit, Sig, Supervisor};
use std::io::{BufRead, BufReader, Read};
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Where node output goes: `(node name, line, from stderr)`.
pub type LogSink = Arc<dyn Fn(&str, &str, bool) + Send + Sync>;

/// Prints `[name] line` on the stream the line came from.
pub fn console_sink() -> LogSink {
    Arc::new(|name, line, err| {
        if err {
            eprintln!("[{name}] {line}");
        } else {
            println!("[{name}] {line}");
        }
    })
}

pub struct RunOptions {
    /// The twinloop binary that `command:` nodes run.
    pub exe: PathBuf,
    pub sink: LogSink,
    pub mode: ProcessMode,
}

// libc's, linked into every Rust program on Linux; declared here rather than adding a crate.
extern "C" {
    fn kill(pid: i32, sig: i32) -> i32;
    fn prctl(option: i32, ...) -> i32;
    fn signal(signum: i32, handler: usize) -> usize;
}
const SIGINT: i32 = 2;
const SIGKILL: i32 = 9;
const SIGTERM: i32 = 15;
const PR_SET_PDEATHSIG: i32 = 1;

static STOP_REQUESTED: AtomicBool = AtomicBool::new(false);

extern "C" fn on_stop_signal(_sig: i32) {
    // Only an atomic store: async-signal-safe.
    STOP_REQUESTED.store(true, Ordering::SeqCst);
}

/// Installs SIGINT/SIGTERM handlers that set the returned flag (for [`run`]'s `stop`).
pub fn stop_on_signals() -> &'static AtomicBool {
    let handler: extern "C" fn(i32) = on_stop_signal;
    for sig in [SIGINT, SIGTERM] {
        // SAFETY: the handler only stores to an atomic.
        unsafe {
            signal(sig, handler as usize);
        }
    }
    &STOP_REQUESTED
}

trait Unit {
    fn poll(&mut self) -> Option<Exit>;
    fn signal(&mut self, sig: Sig);
}

struct ChildUnit {
    child: Child,
}

impl Unit for ChildUnit {
    fn poll(&mut self) -> Option<Exit> {
        match self.child.try_wait() {
            Ok(Some(st)) => Some({
                // The node's leader is gone: whatever it left in its process group (a shell's
                // background job ignores SIGINT) goes with it. The group id cannot be reused
                // while a member lives, so this reaches only the node's own leftovers.
                if let Ok(pid) = i32::try_from(self.child.id()) {
                    // SAFETY: kill(2) has no memory effects; an empty group only yields ESRCH.
                    unsafe {
                        kill(-pid, SIGKILL);
                    }
                }
                match (st.code(), st.signal()) {
                    (Some(c), _) => Exit::Code(c),
                    (None, Some(s)) => Exit::Signal(s),
                    (None, None) => Exit::Code(1),
                }
            }),
            Ok(None) => None,
            Err(_) => Some(Exit::Code(1)),
        }
    }

    fn signal(&mut self, sig: Sig) {
        let s = match sig {
            Sig::Int => SIGINT,
            Sig::Term => SIGTERM,
            Sig::Kill => SIGKILL,
        };
        if let Ok(pid) = i32::try_from(self.child.id()) {
            // The child leads its own process group: signal the group so helpers it started
            // go too.
            // SAFETY: kill(2) has no memory effects; a stale pid group only yields ESRCH.
            unsafe {
                kill(-pid, s);
            }
        }
    }
}

struct ThreadUnit {
    handle: Option<std::thread::JoinHandle<i32>>,
}

impl Unit for ThreadUnit {
    fn poll(&mut self) -> Option<Exit> {
        if self.handle.as_ref().is_some_and(|h| h.is_finished()) {
            let code = self
                .handle
                .take()
                .map(|h| h.join().unwrap_or(101))
                .unwrap_or(1);
            return Some(Exit::Code(code));
        }
        None
    }

    fn signal(&mut self, sig: Sig) {
        // Threads share the process-wide shutdown flag: one node cannot be stopped alone, and
        // a thread cannot be killed (the process exit ends it).
        if sig != Sig::Kill {
            twinloop_runtime::node::request_shutdown();
        }
    }
}

fn forward(name: String, stream: impl Read + Send + 'static, err: bool, sink: LogSink) {
    let _ = std::thread::Builder::new()
        .name(format!("log-{name}"))
        .spawn(move || {
            let mut r = BufReader::new(stream);
            let mut buf = Vec::new();
            loop {
                buf.clear();
                match r.read_until(b'\n', &mut buf) {
                    Ok(0) | Err(_) => break,
                    Ok(_) => {
                        let line = String::from_utf8_lossy(&buf);
                        sink(&name, line.trim_end_matches(['\n', '\r']), err);
                    }
                }
            }
        });
}

fn spawn_process(node: &NodeSpec, opts: &RunOptions) -> std::io::Result<ChildUnit> {
    let mut cmd = match &node.program {
        Program::Twinloop(words) => {
            let mut c = Command::new(&opts.exe);
            c.args(words);
            c
        }
        Program::Exec(words) => {
            let (prog, rest) = words
                .split_first()
                .ok_or_else(|| std::io::Error::other("empty exec"))?;
            let mut c = Command::new(prog);
            c.args(rest);
            c
        }
    };
    cmd.args(&node.args)
        .envs(&node.env)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .process_group(0);
    // SAFETY: prctl is async-signal-safe; between fork and exec nothing else runs. It makes the
    // kernel send SIGTERM to the child if the launcher dies without stopping it (no orphans).
    unsafe {
        cmd.pre_exec(|| {
            prctl(PR_SET_PDEATHSIG, SIGTERM as std::ffi::c_ulong);
            Ok(())
        });
    }
    let mut child = cmd.spawn()?;
    if let Some(out) = child.stdout.take() {
        forward(node.name.clone(), out, false, Arc::clone(&opts.sink));
    }
    if let Some(err) = child.stderr.take() {
        forward(node.name.clone(), err, true, Arc::clone(&opts.sink));
    }
    Ok(ChildUnit { child })
}

fn spawn_thread(node: &NodeSpec, sink: LogSink) -> std::io::Result<ThreadUnit> {
    let Program::Twinloop(words) = &node.program else {
        return Err(std::io::Error::other("not a twinloop node"));
    };
    let argv: Vec<String> = words.iter().chain(&node.args).cloned().collect();
    let name = node.name.clone();
    let handle = std::thread::Builder::new()
        .name(format!("node-{name}"))
        .spawn(move || match crate::launch::run_in_thread(argv) {
            Ok(()) => 0,
            Err(e) => {
                sink(&name, &format!("error: {e:#}"), true);
                1
            }
        })?;
    Ok(ThreadUnit {
        handle: Some(handle),
    })
}

/// In single-process mode, which nodes still need a process of their own.
pub fn needs_process(node: &NodeSpec, mode: ProcessMode) -> bool {
    mode == ProcessMode::Separate
        || matches!(node.program, Program::Exec(_))
        || !node.env.is_empty()
}

/// Runs the launch until every node is done; `stop` set (by a signal handler or a caller)
/// requests a clean stop, and setting it again escalates. Returns the launch's exit code.
pub fn run(spec: &LaunchSpec, opts: &RunOptions, stop: &AtomicBool) -> i32 {
    let say = |msg: &str| (opts.sink)("launch", msg, true);
    let nodes: Vec<_> = spec
        .nodes
        .iter()
        .map(|n| (n.name.clone(), n.restart, n.required))
        .collect();
    let mut sup = Supervisor::new(&nodes, spec.shutdown_grace_s, Backoff::default());
    for (i, n) in spec.nodes.iter().enumerate() {
        if n.is_recorder() {
            sup.stop_last(i);
        }
    }
    let mut units: Vec<Option<Box<dyn Unit>>> = spec.nodes.iter().map(|_| None).collect();
    let t0 = Instant::now();
    let now = || t0.elapsed().as_secs_f64();
    let mut pending: Vec<Action> = vec![];
    loop {
        if stop.swap(false, Ordering::SeqCst) {
            if !sup.is_stopping() {
                say(if spec.nodes.iter().any(NodeSpec::is_recorder) {
                    "stopping all nodes (SIGINT; recorders once the rest have ended)"
                } else {
                    "stopping all nodes (SIGINT)"
                });
            }
            pending.extend(sup.stop(now()));
        }
        for (i, slot) in units.iter_mut().enumerate() {
            if let Some(u) = slot {
                if let Some(exit) = u.poll() {
                    *slot = None;
                    pending.extend(sup.exited(i, exit, now()));
                }
            }
        }
        pending.extend(sup.tick(now()));
        for action in pending.drain(..) {
            match action {
                Action::Say(msg) => say(&msg),
                Action::Signal(i, sig) => {
                    if let Some(Some(u)) = units.get_mut(i) {
                        u.signal(sig);
                    }
                }
                Action::Start(i) => {
                    let Some(node) = spec.nodes.get(i) else {
                        continue;
                    };
                    let unit: std::io::Result<Box<dyn Unit>> = if needs_process(node, opts.mode) {
                        spawn_process(node, opts).map(|u| Box::new(u) as Box<dyn Unit>)
                    } else {
                        spawn_thread(node, Arc::clone(&opts.sink))
                            .map(|u| Box::new(u) as Box<dyn Unit>)
                    };
                    match unit {
                        Ok(u) => {
                            if let Some(slot) = units.get_mut(i) {
                                *slot = Some(u);
                            }
                            sup.started(i, now());
                        }
                        Err(e) => {
                            say(&format!("cannot start {}: {e}", sup.name(i)));
                            sup.started(i, now());
                            let acts = sup.exited(i, Exit::Code(127), now());
                            for a in acts {
                                if let Action::Say(m) = &a {
                                    say(m);
                                } else {
                                    // Re-handled next pass (signals to the others, restarts).
                                    pending_push(&mut units, &a);
                                }
                            }
                        }
                    }
                }
            }
        }
        if let Some(code) = sup.finished() {
            return code;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Signals decided while handling a failed start are applied at once.
fn pending_push(units: &mut [Option<Box<dyn Unit>>], action: &Action) {
    if let Action::Signal(i, sig) = action {
        if let Some(Some(u)) = units.get_mut(*i) {
            u.signal(*sig);
        }
    }
}
