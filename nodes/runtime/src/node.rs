//! A ROS 2 node built from the command line conventions: name, namespace, remaps, typed
//! parameters (served to rclpy), `ROS_DOMAIN_ID`, `use_sim_time` with a real
//! rosgraph_msgs/Clock, logging to stderr and `/rosout`, and a clean leave on SIGINT/SIGTERM.

use crate::args::{ArgsError, LogLevel, RosArgs};
use crate::names;
use crate::params::{params_file_overrides, NodeConfig, ParamBinding, ParamError, ParamValue};
use ros2_client::action::{
    ActionClient, ActionClientQosPolicies, ActionServer, ActionServerQosPolicies,
};
use ros2_client::{
    ActionTypeName, Client, Context, MessageTypeName, Name, NodeName, NodeOptions, Publisher,
    QosProfile, RosoutRaw, Server, ServiceMapping, ServiceTypeName, Subscription,
};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};
use thiserror::Error;
use twinloop_msgs::{Clock, RosAction, RosMessage, RosService};

#[derive(Debug, Error)]
pub enum RuntimeError {
    #[error(transparent)]
    Args(#[from] ArgsError),
    #[error(transparent)]
    Params(#[from] ParamError),
    #[error("invalid name `{name}`: {reason}")]
    Name { name: String, reason: String },
    #[error("ROS_DOMAIN_ID `{0}` is not a number in 0..=232")]
    DomainId(String),
    #[error("DDS: {0}")]
    Dds(String),
}

fn dds<E: std::fmt::Debug>(e: E) -> RuntimeError {
    RuntimeError::Dds(format!("{e:?}"))
}

/// Process-wide shutdown flag, set by SIGINT/SIGTERM (or by [`request_shutdown`]).
fn shutdown_flag() -> &'static Arc<AtomicBool> {
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
            // A failure here only means the default handler stays: the process still stops.
            let _ = signal_hook::flag::register(sig, Arc::clone(&flag));
        }
        flag
    })
}

pub fn request_shutdown() {
    shutdown_flag().store(true, Ordering::SeqCst);
}

/// True once SIGINT/SIGTERM came (or [`request_shutdown`] was called).
pub fn shutdown_requested() -> bool {
    shutdown_flag().load(Ordering::SeqCst)
}

/// Reads `ROS_DOMAIN_ID` (default 0), as rcl does.
pub fn domain_id_from_env() -> Result<u16, RuntimeError> {
    match std::env::var("ROS_DOMAIN_ID") {
        Ok(s) if s.trim().is_empty() => Ok(0),
        Ok(s) => s
            .trim()
            .parse::<u16>()
            .ok()
            .filter(|d| *d <= 232)
            .ok_or(RuntimeError::DomainId(s)),
        Err(_) => Ok(0),
    }
}

/// The process's DDS participant. Held here only while nodes use it: the last node to go
/// takes it out, so the participant is dropped and peers are told it left.
static SHARED_CONTEXT: OnceLock<Mutex<Option<Context>>> = OnceLock::new();
static LIVE_NODES: Mutex<usize> = Mutex::new(0);

fn release_shared_context_if_unused() {
    let mut live = LIVE_NODES.lock().unwrap_or_else(|e| e.into_inner());
    *live = live.saturating_sub(1);
    if *live == 0 {
        if let Some(cell) = SHARED_CONTEXT.get() {
            cell.lock().unwrap_or_else(|e| e.into_inner()).take();
        }
    }
}

/// One DDS participant per process, shared by every node in it (as rclcpp's default context).
pub fn shared_context() -> Result<Context, RuntimeError> {
    let cell = SHARED_CONTEXT.get_or_init(|| Mutex::new(None));
    let mut guard = cell.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(ctx) = guard.as_ref() {
        return Ok(ctx.clone());
    }
    // Our own participant, not Context::with_options: the settings that make large messages
    // work with Fast DDS peers are in crate::transport.
    let (participant, report) =
        crate::transport::participant(domain_id_from_env()?).map_err(dds)?;
    for w in &report.warnings {
        eprintln!("[WARN] [twinloop.transport]: {w}");
    }
    let ctx = Context::from_domain_participant(participant).map_err(dds)?;
    *guard = Some(ctx.clone());
    Ok(ctx)
}

/// The process's monotonic time origin (rate limiting of log lines counts from it).
fn process_epoch() -> Instant {
    static EPOCH: OnceLock<Instant> = OnceLock::new();
    *EPOCH.get_or_init(Instant::now)
}

/// Logging for one node: ROS's console format on stderr, and `/rosout`.
#[derive(Clone)]
pub struct Logger {
    name: String,
    level: LogLevel,
    rosout: Arc<ros2_client::NodeLoggingHandle>,
    throttle: Arc<Mutex<twinloop_common::LogLimiter>>,
}

impl Logger {
    pub fn log(&self, level: LogLevel, msg: &str) {
        if level < self.level {
            return;
        }
        let now = ros2_client::SystemTime::now().to_nanos();
        let tag = match level {
            LogLevel::Debug => "DEBUG",
            LogLevel::Info => "INFO",
            LogLevel::Warn => "WARN",
            LogLevel::Error => "ERROR",
            LogLevel::Fatal => "FATAL",
        };
        eprintln!(
            "[{tag}] [{}.{:09}] [{}]: {msg}",
            now / 1_000_000_000,
            now % 1_000_000_000,
            self.name
        );
        let ros_level = match level {
            LogLevel::Debug => ros2_client::log::LogLevel::Debug,
            LogLevel::Info => ros2_client::log::LogLevel::Info,
            LogLevel::Warn => ros2_client::log::LogLevel::Warn,
            LogLevel::Error => ros2_client::log::LogLevel::Error,
            LogLevel::Fatal => ros2_client::log::LogLevel::Fatal,
        };
        let stamp = ros2_client::ROSTime::from_nanos(now).into();
        self.rosout
            .rosout_raw(stamp, ros_level, &self.name, msg, "", "", 0);
    }

    /// Logs at most once per `period` for each `key` (a rate-limited warning), saying how
    /// many lines of that key were held back since the last one.
    pub fn throttled(&self, key: &str, period: Duration, level: LogLevel, msg: &str) {
        let now_ns = process_epoch().elapsed().as_nanos() as i64;
        let held = self
            .throttle
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .allow_every(key, now_ns, period.as_nanos() as i64);
        match held {
            Some(0) => self.log(level, msg),
            Some(n) => self.log(
                level,
                &format!("{msg} ({n} more like it since the last report)"),
            ),
            None => {}
        }
    }

    pub fn debug(&self, msg: &str) {
        self.log(LogLevel::Debug, msg)
    }
    pub fn info(&self, msg: &str) {
        self.log(LogLevel::Info, msg)
    }
    pub fn warn(&self, msg: &str) {
        self.log(LogLevel::Warn, msg)
    }
    pub fn error(&self, msg: &str) {
        self.log(LogLevel::Error, msg)
    }
}

/// The node's notion of time: wall clock, or the latest `/clock` under `use_sim_time`.
pub struct RosClock {
    sim: Option<Subscription<Clock>>,
    last_sim_ns: Mutex<i64>,
}

/// The ros2-client action client of a [`RosAction`].
pub type RosActionClient<A> =
    ActionClient<<A as RosAction>::Goal, <A as RosAction>::Result, <A as RosAction>::Feedback>;
/// The ros2-client action server of a [`RosAction`].
pub type RosActionServer<A> =
    ActionServer<<A as RosAction>::Goal, <A as RosAction>::Result, <A as RosAction>::Feedback>;

impl RosClock {
    /// Nanoseconds since the epoch (wall) or since the sim's start (sim time; 0 until the
    /// first `/clock` arrives, as in rclcpp).
    pub fn now_ns(&self) -> i64 {
        match &self.sim {
            None => ros2_client::SystemTime::now().to_nanos(),
            Some(sub) => {
                let mut last = self.last_sim_ns.lock().unwrap_or_else(|e| e.into_inner());
                while let Ok(Some((c, _))) = sub.take() {
                    *last = c.clock.as_nanos();
                }
                *last
            }
        }
    }

    pub fn is_sim(&self) -> bool {
        self.sim.is_some()
    }
}

/// A running ROS 2 node with typed config `C`.
pub struct RosNode<C: NodeConfig> {
    // Field order is drop order: the node must go before the spinner thread is joined and
    // the context dropped, so RustDDS can tell peers we left.
    node: std::mem::ManuallyDrop<ros2_client::Node>,
    spinner: Option<std::thread::JoinHandle<()>>,
    endpoints: Arc<Mutex<Vec<crate::graph::LocalEndpoint>>>,
    watcher_stop: Arc<AtomicBool>,
    watcher: Option<std::thread::JoinHandle<()>>,
    pub params: Arc<ParamBinding<C>>,
    pub clock: RosClock,
    pub log: Logger,
    args: RosArgs,
    name: String,
    namespace: String,
    _context: Context,
}

impl<C: NodeConfig> RosNode<C> {
    /// Creates a node named `default_name` (overridable by `__node`) from the process's
    /// command line; returns it and the arguments outside `--ros-args`.
    pub fn from_args(
        default_name: &str,
        argv: Vec<String>,
    ) -> Result<(Self, Vec<String>), RuntimeError> {
        let (args, rest) = RosArgs::parse(argv)?;
        Ok((Self::new(default_name, args, C::default())?, rest))
    }

    pub fn new(default_name: &str, args: RosArgs, defaults: C) -> Result<Self, RuntimeError> {
        let _ = shutdown_flag();
        crate::liblog::init_from_env();
        let name = args
            .node_name_override(default_name)
            .unwrap_or(default_name)
            .to_string();
        let namespace =
            names::normalize_namespace(args.namespace_override(default_name).unwrap_or("/"));
        let fq = names::expand("~", &namespace, &name);

        let mut overrides = Vec::new();
        for file in &args.params_files {
            overrides.extend(params_file_overrides(file, &fq)?);
        }
        overrides.extend(
            args.params
                .iter()
                .map(|(n, v)| (n.clone(), v.clone(), false)),
        );
        let use_sim_time = overrides
            .iter()
            .rev()
            .find(|(n, _, _)| n == "use_sim_time")
            .map(|(_, v, _)| matches!(v, ParamValue::Boolean(true)))
            .unwrap_or(false);
        let params = Arc::new(ParamBinding::new(&fq, defaults, overrides)?);

        let (validate, commit) = (Arc::clone(&params), Arc::clone(&params));
        let mut options = NodeOptions::new()
            .enable_rosout(true)
            .declare_parameter("use_sim_time", ParamValue::Boolean(use_sim_time))
            .parameter_validator(Box::new(move |name, value| {
                validate.try_set(name, value, false)
            }))
            .parameter_set_action(Box::new(move |name, value| {
                commit.try_set(name, value, true)
            }));
        for (pname, value) in params.parameters() {
            options = options.declare_parameter(&pname, value);
        }

        let context = shared_context()?;
        *LIVE_NODES.lock().unwrap_or_else(|e| e.into_inner()) += 1;
        let node_name = NodeName::new(&namespace, &name).map_err(|e| RuntimeError::Name {
            name: fq.clone(),
            reason: format!("{e:?}"),
        })?;
        let mut node = context.new_node(node_name, options).map_err(dds)?;
        let spinner = node.spinner().map_err(dds)?;
        let spin_thread = std::thread::Builder::new()
            .name(format!("{name}-spin"))
            .spawn(move || {
                let _ = smol::block_on(spinner.spin());
            })
            .map_err(dds)?;

        let log = Logger {
            name: if namespace == "/" {
                name.clone()
            } else {
                format!(
                    "{}.{}",
                    namespace.trim_start_matches('/').replace('/', "."),
                    name
                )
            },
            level: args.log_level.unwrap_or(LogLevel::Info),
            rosout: Arc::new(node.logging_handle()),
            throttle: Arc::default(),
        };
        let endpoints: Arc<Mutex<Vec<crate::graph::LocalEndpoint>>> = Arc::default();
        let watcher_stop = Arc::new(AtomicBool::new(false));
        let watcher = spawn_qos_watcher(
            context.clone(),
            Arc::clone(&endpoints),
            log.clone(),
            Arc::clone(&watcher_stop),
        );
        let mut me = RosNode {
            node: std::mem::ManuallyDrop::new(node),
            spinner: Some(spin_thread),
            endpoints,
            watcher_stop,
            watcher,
            params,
            clock: RosClock {
                sim: None,
                last_sim_ns: Mutex::new(0),
            },
            log,
            args,
            name,
            namespace,
            _context: context,
        };
        if use_sim_time {
            let sub = me.subscription::<Clock>("/clock", crate::qos::clock())?;
            me.clock.sim = Some(sub);
        }
        Ok(me)
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn namespace(&self) -> &str {
        &self.namespace
    }

    pub fn fully_qualified_name(&self) -> String {
        names::expand("~", &self.namespace, &self.name)
    }

    /// The expanded, remapped name of a topic or service.
    pub fn resolve(&self, name: &str) -> String {
        names::resolve(&self.args, name, &self.namespace, &self.name)
    }

    pub fn now_ns(&self) -> i64 {
        self.clock.now_ns()
    }

    /// False once SIGINT/SIGTERM arrived.
    pub fn ok(&self) -> bool {
        !shutdown_flag().load(Ordering::SeqCst)
    }

    pub fn ros_node(&mut self) -> &mut ros2_client::Node {
        &mut self.node
    }

    fn topic<M: RosMessage>(
        &mut self,
        topic: &str,
        qos: &QosProfile,
    ) -> Result<rustdds::Topic, RuntimeError> {
        let full = self.resolve(topic);
        let name = Name::parse(&full).map_err(|e| RuntimeError::Name {
            name: full.clone(),
            reason: format!("{e:?}"),
        })?;
        let (pkg, ty) = M::package_and_name();
        self.node
            .create_topic(&name, MessageTypeName::new(pkg, ty), qos)
            .map_err(dds)
    }

    pub fn publisher<M: RosMessage>(
        &mut self,
        topic: &str,
        qos: QosProfile,
    ) -> Result<Publisher<M>, RuntimeError> {
        let t = self.topic::<M>(topic, &qos)?;
        self.remember(topic, true, &qos);
        self.node.create_publisher(&t, Some(qos)).map_err(dds)
    }

    pub fn subscription<M: RosMessage>(
        &mut self,
        topic: &str,
        qos: QosProfile,
    ) -> Result<Subscription<M>, RuntimeError> {
        let t = self.topic::<M>(topic, &qos)?;
        self.remember(topic, false, &qos);
        self.node.create_subscription(&t, Some(qos)).map_err(dds)
    }

    /// Records an endpoint for the QoS compatibility watcher.
    pub fn remember(&self, topic: &str, publisher: bool, qos: &QosProfile) {
        let ep = crate::graph::LocalEndpoint {
            topic: self.resolve(topic),
            publisher,
            qos: qos.clone(),
        };
        self.endpoints
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(ep);
    }

    fn service_name<S: RosService>(
        &self,
        name: &str,
    ) -> Result<(Name, ServiceTypeName), RuntimeError> {
        let full = self.resolve(name);
        let n = Name::parse(&full).map_err(|e| RuntimeError::Name {
            name: full.clone(),
            reason: format!("{e:?}"),
        })?;
        let (pkg, ty) = twinloop_msgs::split_type_name(S::TYPE_NAME).unwrap_or(("", S::TYPE_NAME));
        Ok((n, ServiceTypeName::new(pkg, ty)))
    }

    pub fn server<S: RosService>(
        &mut self,
        name: &str,
    ) -> Result<Server<S::Request, S::Response>, RuntimeError> {
        let (n, t) = self.service_name::<S>(name)?;
        let q = crate::qos::services();
        self.node
            .create_server(ServiceMapping::Enhanced, &n, &t, q.clone(), q)
            .map_err(dds)
    }

    pub fn client<S: RosService>(
        &mut self,
        name: &str,
    ) -> Result<Client<S::Request, S::Response>, RuntimeError> {
        let (n, t) = self.service_name::<S>(name)?;
        let q = crate::qos::services();
        self.node
            .create_client(ServiceMapping::Enhanced, &n, &t, q.clone(), q)
            .map_err(dds)
    }

    fn action_name<A: RosAction>(
        &self,
        name: &str,
    ) -> Result<(Name, ActionTypeName), RuntimeError> {
        let full = self.resolve(name);
        let n = Name::parse(&full).map_err(|e| RuntimeError::Name {
            name: full.clone(),
            reason: format!("{e:?}"),
        })?;
        let (pkg, ty) = twinloop_msgs::split_type_name(A::TYPE_NAME).unwrap_or(("", A::TYPE_NAME));
        Ok((n, ActionTypeName::new(pkg, ty)))
    }

    /// An action client with rcl's default QoS (services reliable, status latched).
    pub fn action_client<A: RosAction>(
        &mut self,
        name: &str,
    ) -> Result<RosActionClient<A>, RuntimeError> {
        let (n, t) = self.action_name::<A>(name)?;
        let q = crate::qos::services();
        let policies = ActionClientQosPolicies {
            goal_service: q.clone(),
            result_service: q.clone(),
            cancel_service: q.clone(),
            feedback_subscription: crate::qos::reliable(),
            status_subscription: crate::qos::action_status(),
        };
        self.node
            .create_action_client(ServiceMapping::Enhanced, &n, &t, policies)
            .map_err(dds)
    }

    /// An action server with rcl's default QoS.
    pub fn action_server<A: RosAction>(
        &mut self,
        name: &str,
    ) -> Result<RosActionServer<A>, RuntimeError> {
        let (n, t) = self.action_name::<A>(name)?;
        let q = crate::qos::services();
        let policies = ActionServerQosPolicies {
            goal_service: q.clone(),
            result_service: q.clone(),
            cancel_service: q.clone(),
            feedback_publisher: crate::qos::reliable(),
            status_publisher: crate::qos::action_status(),
        };
        self.node
            .create_action_server(ServiceMapping::Enhanced, &n, &t, policies)
            .map_err(dds)
    }

    /// Sleeps until `deadline`, waking early on shutdown. Returns false if shutting down.
    pub fn sleep_until(&self, deadline: Instant) -> bool {
        while self.ok() {
            let now = Instant::now();
            if now >= deadline {
                return true;
            }
            std::thread::sleep((deadline - now).min(Duration::from_millis(50)));
        }
        false
    }
}

/// Every second, compares this node's endpoints with the discovered remote ones and warns once
/// per incompatible pair (DDS silently never matches them otherwise).
fn spawn_qos_watcher(
    ctx: Context,
    endpoints: Arc<Mutex<Vec<crate::graph::LocalEndpoint>>>,
    log: Logger,
    stop: Arc<AtomicBool>,
) -> Option<std::thread::JoinHandle<()>> {
    std::thread::Builder::new()
        .name("qos-watch".into())
        .spawn(move || {
            let mut reported = std::collections::HashSet::new();
            while !stop.load(Ordering::SeqCst) {
                let ours = endpoints.lock().unwrap_or_else(|e| e.into_inner()).clone();
                for (key, msg) in crate::graph::qos_incompatibilities(&ctx, &ours) {
                    if reported.insert(key) {
                        log.warn(&msg);
                    }
                }
                for _ in 0..10 {
                    if stop.load(Ordering::SeqCst) {
                        return;
                    }
                    std::thread::sleep(Duration::from_millis(100));
                }
            }
        })
        .ok()
}

impl<C: NodeConfig> Drop for RosNode<C> {
    fn drop(&mut self) {
        self.watcher_stop.store(true, Ordering::SeqCst);
        if let Some(t) = self.watcher.take() {
            let _ = t.join();
        }
        self.node.stop_spinner();
        if let Some(t) = self.spinner.take() {
            let _ = t.join();
        }
        // SAFETY: `node` is never used again; this is its only drop.
        unsafe { std::mem::ManuallyDrop::drop(&mut self.node) };
        // Dropping the node publishes the participant's updated node list (reliable); give it a
        // moment on the wire before the participant itself goes, or peers keep a ghost node.
        std::thread::sleep(Duration::from_millis(150));
        // Our own `_context` clone goes last (field order), after the shared one.
        release_shared_context_if_unused();
    }
}
