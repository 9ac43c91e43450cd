//! `twinloop topic list|echo|hz|bw|info|type|find|pub` and `twinloop node list`: what
//! `ros2 topic` and `ros2 node` give a user, since the ros2 CLI is not installable from PyPI.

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
        /// Print only this field (`pose.position`; `.` separates sub-fields).
        #[arg(long)]
        field: Option<String>,
        /// Leave array fields out (print their type and length).
        #[arg(long)]
        no_arr: bool,
        /// Leave string fields out (print their length).
        #[arg(long)]
        no_str: bool,
        #[command(flatten)]
        discovery: Discovery,
    },
    /// Print the bandwidth a topic uses.
    Bw {
        topic: String,
        /// Bandwidth over the last N messages.
        #[arg(short = 'w', long, default_value_t = 100)]
        window: usize,
        /// Exit after this many seconds (default: until Ctrl-C).
        #[arg(long)]
        duration: Option<f64>,
        #[command(flatten)]
        discovery: Discovery,
    },
    /// Print a topic's type and how many publish and subscribe (`-v`: each endpoint's node,
    /// GID and QoS).
    Info {
        topic: String,
        #[arg(short = 'v', long)]
        verbose: bool,
        #[command(flatten)]
        discovery: Discovery,
    },
    /// Print a topic's type.
    Type {
        topic: String,
        #[command(flatten)]
        discovery: Discovery,
    },
    /// List the topics of a message type.
    Find {
        topic_type: String,
        /// Print how many instead.
        #[arg(short = 'c', long = "count-topics")]
        count_topics: bool,
        #[command(flatten)]
        discovery: Discovery,
    },
    /// Publish a message whose fields are given in YAML (`'{data: hello}'`), as ros2 topic pub.
    Pub(PubArgs),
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
    /// Print a node's subscribers, publishers, service servers and clients, action servers
    /// and clients, with their types.
    Info {
        node_name: String,
        #[command(flatten)]
        discovery: Discovery,
    },
}

#[derive(Subcommand)]
pub enum ServiceCommand {
    /// List services (`-t`: with types).
    List {
        #[arg(short = 't', long = "show-types")]
        show_types: bool,
        #[command(flatten)]
        discovery: Discovery,
    },
    /// Print a service's type.
    Type {
        service_name: String,
        #[command(flatten)]
        discovery: Discovery,
    },
    /// Call a service with a request whose fields are given in YAML (its type's definition
    /// must be one twinloop knows: std_srvs, rosbag2_interfaces).
    Call {
        service_name: String,
        service_type: String,
        #[arg(default_value = "{}")]
        values: String,
        /// Call at this rate in Hz (default: once).
        #[arg(short = 'r', long)]
        rate: Option<f64>,
        /// Seconds to wait for each response.
        #[arg(long, default_value_t = 10.0)]
        timeout: f64,
    },
    /// List the services of a type.
    Find {
        service_type: String,
        #[arg(short = 'c', long = "count-services")]
        count_services: bool,
        #[command(flatten)]
        discovery: Discovery,
    },
}

#[derive(Args)]
pub struct PubArgs {
    topic: String,
    /// The message type (`std_msgs/msg/String`, or `std_msgs/String`).
    message_type: String,
    /// The fields in YAML; the rest keep their defaults. A `std_msgs/Header` given as `auto`
    /// and a `builtin_interfaces/Time` given as `now` are stamped at each publish.
    #[arg(default_value = "{}", conflicts_with = "stdin")]
    values: String,
    /// Read the values from standard input.
    #[arg(long)]
    stdin: bool,
    /// Publishing rate in Hz.
    #[arg(short = 'r', long, default_value_t = 1.0)]
    rate: f64,
    /// Print only every N-th message (0: none).
    #[arg(short = 'p', long = "print", default_value_t = 1)]
    print_nth: u64,
    /// Publish one message and exit.
    #[arg(short = '1', long, conflicts_with = "times")]
    once: bool,
    /// Publish this many messages and exit (0: until Ctrl-C).
    #[arg(short = 't', long, default_value_t = 0)]
    times: u64,
    /// Wait for this many matching subscriptions first (default 1 with --once/--times, else 0).
    #[arg(short = 'w', long)]
    wait_matching_subscriptions: Option<usize>,
    /// Give up waiting for subscriptions after this long.
    #[arg(long)]
    max_wait_time_secs: Option<f64>,
    /// Stay up this long after the last message (so it is delivered).
    #[arg(long, default_value_t = 0.1)]
    keep_alive: f64,
    /// The publishing node's name.
    #[arg(short = 'n', long)]
    node_name: Option<String>,
    #[command(flatten)]
    qos: QosArgs,
}

/// ros2cli's QoS flags: a preset, then the policies given on top of it.
#[derive(Args)]
pub struct QosArgs {
    /// default | system_default | sensor_data | services_default | parameters | parameter_events
    /// | action_status_default
    #[arg(long, default_value = "default")]
    qos_profile: String,
    /// system_default | reliable | best_effort
    #[arg(long)]
    qos_reliability: Option<String>,
    /// system_default | volatile | transient_local
    #[arg(long)]
    qos_durability: Option<String>,
    /// Queue size (keep_last).
    #[arg(long)]
    qos_depth: Option<usize>,
    /// system_default | keep_last | keep_all
    #[arg(long)]
    qos_history: Option<String>,
}

impl QosArgs {
    fn profile(&self) -> Result<ros2_client::QosProfile> {
        use ros2_client::qos::{Durability, History, Reliability};
        use twinloop_runtime::qos;
        let mut q = match self.qos_profile.as_str() {
            "default" | "system_default" | "services_default" => qos::reliable(),
            "sensor_data" => qos::sensor(),
            "parameters" => qos::reliable().history(History::KeepLast { depth: 1000 }),
            "parameter_events" => qos::reliable().history(History::KeepLast { depth: 1000 }),
            "action_status_default" => qos::action_status(),
            other => bail!("unknown --qos-profile {other}"),
        };
        match self.qos_reliability.as_deref() {
            None | Some("system_default") => {}
            Some("reliable") => q = q.reliability(qos::reliable().reliability),
            Some("best_effort") => q = q.reliability(Reliability::BestEffort),
            Some(other) => bail!("unknown --qos-reliability {other}"),
        }
        match self.qos_durability.as_deref() {
            None | Some("system_default") => {}
            Some("volatile") => q = q.durability(Durability::Volatile),
            Some("transient_local") => q = q.durability(Durability::TransientLocal),
            Some(other) => bail!("unknown --qos-durability {other}"),
        }
        match self.qos_history.as_deref() {
            None | Some("system_default") | Some("keep_last") => {}
            Some("keep_all") => q = q.history(History::KeepAll),
            Some(other) => bail!("unknown --qos-history {other}"),
        }
        if let Some(depth) = self.qos_depth {
            if self.qos_history.as_deref() != Some("keep_all") {
                q = q.history(History::KeepLast { depth });
            }
        }
        Ok(q)
    }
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
    let mut node = match &cmd {
        TopicCommand::Pub(PubArgs {
            node_name: Some(name),
            ..
        }) => RosNode::new(name, args, ())?,
        _ => cli_node(args)?,
    };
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
            field,
            no_arr,
            no_str,
            discovery,
        } => {
            let topic = node.resolve(&topic);
            let (ty, sub) = subscribe(&mut node, &topic, discovery)?;
            let defs = Definitions::builtin();
            if !defs.contains(&ty) {
                bail!("topic {topic} has type {ty}, which twinloop has no definition for; cannot echo it");
            }
            let path: Option<Vec<&str>> = field
                .as_deref()
                .map(|f| f.split('.').filter(|p| !p.is_empty()).collect());
            if path.as_ref().is_some_and(|p| p.is_empty()) {
                bail!("Invalid field value '{}'", field.unwrap_or_default());
            }
            let limit = if once { Some(1) } else { count };
            let truncate = (!full_length).then_some(truncate_length);
            let mut printed = 0;
            while node.ok() && limit.is_none_or(|l| printed < l) {
                match sub.take()? {
                    Some(msg) => {
                        match dynamic::decode(&defs, &ty, &msg.payload) {
                            Ok(v) => {
                                let v = if no_arr || no_str {
                                    elide(&defs, &ty, v, no_arr, no_str)
                                } else {
                                    v
                                };
                                match &path {
                                    None => println!(
                                        "{}---",
                                        twinloop_msgs::yaml::to_echo_yaml(&v, truncate)
                                    ),
                                    Some(p) => match select(&v, p) {
                                        Some(sub @ dynamic::Value::Struct(_)) => {
                                            println!(
                                                "{}---",
                                                twinloop_msgs::yaml::to_echo_yaml(sub, truncate)
                                            )
                                        }
                                        Some(other) => println!("{}\n---", py_str(other)),
                                        None => bail!(
                                            "Invalid field '{}': {ty} has no such field",
                                            p.join(".")
                                        ),
                                    },
                                }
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
        TopicCommand::Bw {
            topic,
            window,
            duration,
            discovery,
        } => {
            let topic = node.resolve(&topic);
            let (_, sub) = subscribe(&mut node, &topic, discovery)?;
            println!("Subscribed to [{topic}]");
            let start = Instant::now();
            let mut seen: std::collections::VecDeque<(Instant, usize)> = Default::default();
            let mut last_print = Instant::now();
            while node.ok() && duration.is_none_or(|d| start.elapsed().as_secs_f64() < d) {
                while let Some(m) = sub.take()? {
                    seen.push_back((Instant::now(), m.payload.len()));
                    if seen.len() > window {
                        seen.pop_front();
                    }
                }
                if last_print.elapsed() >= Duration::from_secs(1) {
                    last_print = Instant::now();
                    if let Some(line) = bandwidth(&seen, Instant::now()) {
                        println!("{line}");
                    }
                }
                std::thread::sleep(Duration::from_millis(1));
            }
            Ok(())
        }
        TopicCommand::Info {
            topic,
            verbose,
            discovery,
        } => {
            let topic = node.resolve(&topic);
            let found = discover(&node, discovery, |ts| ts.iter().any(|t| t.name == topic));
            let Some(info) = found.into_iter().find(|t| t.name == topic) else {
                bail!("Unknown topic '{topic}'");
            };
            let end = if verbose { "\n\n" } else { "\n" };
            let ty = match info.types.as_slice() {
                [one] => one.clone(),
                many => format!("{many:?}"),
            };
            print!("Type: {ty}{end}");
            let ctx = twinloop_runtime::shared_context()?;
            let me = node.fully_qualified_name();
            let endpoints = match verbose {
                // ros_discovery_info says which node owns each endpoint.
                true => graph::endpoints(&ctx, &topic, Duration::from_secs(1), || node.ok())?,
                false => vec![],
            };
            let own = |e: &&graph::Endpoint| {
                format!("{}/{}", e.node_namespace.trim_end_matches('/'), e.node_name) == me
            };
            print!("Publisher count: {}{end}", info.publishers.len());
            for e in endpoints.iter().filter(|e| e.publisher && !own(e)) {
                print!("{}{end}", endpoint_text(e));
            }
            print!("Subscription count: {}{end}", info.subscriptions);
            for e in endpoints.iter().filter(|e| !e.publisher && !own(e)) {
                print!("{}{end}", endpoint_text(e));
            }
            Ok(())
        }
        TopicCommand::Type { topic, discovery } => {
            let topic = node.resolve(&topic);
            let found = discover(&node, discovery, |ts| ts.iter().any(|t| t.name == topic));
            match found.into_iter().find(|t| t.name == topic) {
                Some(t) => {
                    for ty in t.types {
                        println!("{ty}");
                    }
                    Ok(())
                }
                None => bail!("Unknown topic '{topic}'"),
            }
        }
        TopicCommand::Find {
            topic_type,
            count_topics,
            discovery,
        } => {
            let want = twinloop_msgs::schema::normalize_type_name(&topic_type);
            let found: Vec<String> = discover(&node, discovery, |_| false)
                .into_iter()
                .filter(|t| {
                    t.types
                        .iter()
                        .any(|ty| twinloop_msgs::schema::normalize_type_name(ty) == want)
                })
                .map(|t| t.name)
                .collect();
            if count_topics {
                println!("{}", found.len());
            } else {
                for t in found {
                    println!("{t}");
                }
            }
            Ok(())
        }
        TopicCommand::Pub(a) => publish(&mut node, a),
        TopicCommand::Hz {
            topic,
            window,
            duration,
            discovery,
        } => {
            let topic = node.resolve(&topic);
            let (_, sub) = subscribe(&mut node, &topic, discovery)?;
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

/// `topic pub`: waits for the subscriptions asked for, then publishes at the rate, printing
/// each message as ros2 does (its Python repr).
fn publish(node: &mut RosNode<()>, a: PubArgs) -> Result<()> {
    let ty = twinloop_msgs::schema::normalize_type_name(&a.message_type);
    let defs = Definitions::builtin();
    if !defs.contains(&ty) {
        bail!("The passed message type is invalid: twinloop has no definition of {ty}");
    }
    let text = if a.stdin {
        std::io::read_to_string(std::io::stdin()).context("reading the values from stdin")?
    } else {
        a.values.clone()
    };
    let yaml: serde_yaml::Value = serde_yaml::from_str(&text).context("the values are not YAML")?;
    if !matches!(
        yaml,
        serde_yaml::Value::Mapping(_) | serde_yaml::Value::Null
    ) {
        bail!("The passed value needs to be a dictionary in YAML format");
    }
    let wall_ns = || {
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos() as i64)
    };
    // Checked before waiting for anyone: a typo fails at once.
    let build = |now_ns| -> Result<(dynamic::Value, Vec<u8>)> {
        let v =
            dynamic::from_yaml(&defs, &ty, &yaml, now_ns).context("Failed to populate field")?;
        let bytes = dynamic::encode(&defs, &ty, &v).context("Failed to populate field")?;
        Ok((v, bytes))
    };
    build(wall_ns())?;
    if a.rate.is_nan() || a.rate <= 0.0 {
        bail!("--rate must be positive");
    }
    let times = if a.once { 1 } else { a.times };
    let wait_for = a
        .wait_matching_subscriptions
        .unwrap_or(usize::from(times != 0));
    if wait_for == 0 && a.max_wait_time_secs.is_some() {
        bail!("--max-wait-time-secs option is only effective with --wait-matching-subscriptions, --once or --times");
    }
    let topic = node.resolve(&a.topic);
    let publisher = twinloop_runtime::raw::RawPublisher::new(
        &twinloop_runtime::shared_context()?,
        &topic,
        &ty,
        &a.qos.profile()?,
    )?;
    node.ros_node().register_writer(publisher.gid());
    let waited = Instant::now();
    let mut said = false;
    while publisher.matched_subscriptions() < wait_for {
        if !said {
            println!("Waiting for at least {wait_for} matching subscription(s)...");
            said = true;
        }
        if a.max_wait_time_secs
            .is_some_and(|m| waited.elapsed().as_secs_f64() >= m)
        {
            bail!(
                "Timed out waiting for subscribers: Expected {wait_for} subcribers but only got {} subscribers",
                publisher.matched_subscriptions()
            );
        }
        if !node.ok() {
            return Ok(());
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    println!("publisher: beginning loop");
    let period = Duration::from_secs_f64(1.0 / a.rate);
    let mut next = Instant::now();
    let mut count = 0u64;
    while node.ok() && (times == 0 || count < times) {
        let (v, bytes) = build(wall_ns())?;
        count += 1;
        if a.print_nth > 0 && count.is_multiple_of(a.print_nth) {
            println!("publishing #{count}: {}\n", py_repr(&defs, &ty, &v));
        }
        publisher.publish(&bytes)?;
        if times != 0 && count >= times {
            break;
        }
        next += period;
        while node.ok() && Instant::now() < next {
            std::thread::sleep((next - Instant::now()).min(Duration::from_millis(50)));
        }
    }
    std::thread::sleep(Duration::from_secs_f64(a.keep_alive.max(0.0)));
    publisher.wait_for_acknowledgments(Duration::from_secs(1));
    Ok(())
}

/// A message as Python prints it (`std_msgs.msg.String(data='hi')`), which ros2 topic pub shows.
fn py_repr(defs: &Definitions, ty: &str, v: &dynamic::Value) -> String {
    use dynamic::Value as V;
    let fields = defs
        .get(ty)
        .and_then(|text| twinloop_msgs::schema::parse_fields(ty, text).ok())
        .unwrap_or_default();
    let V::Struct(given) = v else {
        return py_str(v);
    };
    let item = |base: &str, x: &V| match x {
        V::Struct(_) => py_repr(defs, base, x),
        V::Str(s) => py_quote(s),
        other => py_str(other),
    };
    let parts: Vec<String> = given
        .iter()
        // rosidl's placeholder member of an empty message, which Python hides.
        .filter(|(name, _)| name != "structure_needs_at_least_one_member")
        .map(|(name, x)| {
            let base = fields
                .iter()
                .find(|f| f.name == *name)
                .map_or("", |f| f.base_type.as_str());
            let text = match x {
                V::Array(items) => format!(
                    "[{}]",
                    items
                        .iter()
                        .map(|i| item(base, i))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                other => item(base, other),
            };
            format!("{name}={text}")
        })
        .collect();
    format!("{}({})", ty.replace('/', "."), parts.join(", "))
}

fn py_quote(s: &str) -> String {
    format!(
        "'{}'",
        s.replace('\\', "\\\\")
            .replace('\'', "\\'")
            .replace('\n', "\\n")
    )
}

/// A value as Python's str() prints it (what `echo --field` prints for a non-message field).
fn py_str(v: &dynamic::Value) -> String {
    use dynamic::Value as V;
    match v {
        V::Bool(b) => if *b { "True" } else { "False" }.into(),
        V::Int(i) => i.to_string(),
        V::UInt(u) => u.to_string(),
        V::Float(f) if f.is_nan() => "nan".into(),
        V::Float(f) if f.is_infinite() => if *f > 0.0 { "inf" } else { "-inf" }.into(),
        V::Float(f) => {
            // Rust's shortest round-trip form is Python's, but for the exponent's width.
            let t = format!("{f:?}");
            match t.split_once('e') {
                Some((m, e)) => {
                    let (sign, digits) = e.strip_prefix('-').map_or(("+", e), |d| ("-", d));
                    format!("{m}e{sign}{digits:0>2}")
                }
                None => t,
            }
        }
        V::Str(s) => s.clone(),
        V::Array(items) => format!(
            "[{}]",
            items
                .iter()
                .map(|i| match i {
                    V::Str(s) => py_quote(s),
                    other => py_str(other),
                })
                .collect::<Vec<_>>()
                .join(", ")
        ),
        V::Struct(_) => twinloop_msgs::yaml::to_echo_yaml(v, None),
    }
}

/// The field at `path` of a decoded message.
fn select<'a>(v: &'a dynamic::Value, path: &[&str]) -> Option<&'a dynamic::Value> {
    path.iter().try_fold(v, |at, name| match at {
        dynamic::Value::Struct(fields) => fields.iter().find(|(n, _)| n == name).map(|(_, x)| x),
        _ => None,
    })
}

/// `--no-arr` / `--no-str`: array and string fields replaced by what rosidl_runtime_py prints
/// for them (`'<sequence type: double, length: 7>'`, `'<array type: double[36]>'`,
/// `'<string length: 4>'`).
fn elide(
    defs: &Definitions,
    ty: &str,
    v: dynamic::Value,
    no_arr: bool,
    no_str: bool,
) -> dynamic::Value {
    use dynamic::Value as V;
    use twinloop_msgs::schema::ArrayKind;
    let V::Struct(given) = v else { return v };
    let fields = defs
        .get(ty)
        .and_then(|text| twinloop_msgs::schema::parse_fields(ty, text).ok())
        .unwrap_or_default();
    let idl = |t: &str| -> String {
        match t {
            "float64" => "double".into(),
            "float32" => "float".into(),
            "bool" => "boolean".into(),
            "byte" => "octet".into(),
            other => other.replace("/msg/", "/"),
        }
    };
    V::Struct(
        given
            .into_iter()
            .map(|(name, x)| {
                let Some(f) = fields.iter().find(|f| f.name == name) else {
                    return (name, x);
                };
                let x = match (f.array, x) {
                    (ArrayKind::Fixed(n), V::Array(_)) if no_arr => {
                        V::Str(format!("<array type: {}[{n}]>", idl(&f.base_type)))
                    }
                    (ArrayKind::Sequence, V::Array(items)) if no_arr => V::Str(format!(
                        "<sequence type: {}, length: {}>",
                        idl(&f.base_type),
                        items.len()
                    )),
                    (ArrayKind::Scalar, V::Str(s)) if no_str => {
                        V::Str(format!("<string length: {}>", s.len()))
                    }
                    (ArrayKind::Scalar, inner @ V::Struct(_)) => {
                        elide(defs, &f.base_type, inner, no_arr, no_str)
                    }
                    (_, other) => other,
                };
                (name, x)
            })
            .collect(),
    )
}

/// ros2 topic bw's line for the messages seen (arrival, size), or None below two.
fn bandwidth(seen: &std::collections::VecDeque<(Instant, usize)>, now: Instant) -> Option<String> {
    let (first, _) = *seen.front()?;
    if seen.len() < 2 || now <= first {
        return None;
    }
    let sizes: Vec<f64> = seen.iter().map(|(_, s)| *s as f64).collect();
    let total: f64 = sizes.iter().sum();
    let per_s = total / (now - first).as_secs_f64();
    let mean = total / sizes.len() as f64;
    let (min, max) = sizes.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &s| {
        (lo.min(s), hi.max(s))
    });
    let unit = |b: f64| match per_s {
        x if x < 1000.0 => format!("{b:.0} B"),
        x if x < 1_000_000.0 => format!("{:.2} KB", b / 1000.0),
        _ => format!("{:.2} MB", b / 1e6),
    };
    Some(format!(
        "{}/s from {} messages\n\tMessage size mean: {} min: {} max: {}",
        unit(per_s),
        sizes.len(),
        unit(mean),
        unit(min),
        unit(max)
    ))
}

/// One endpoint as rclpy's TopicEndpointInfo prints it (`ros2 topic info -v`). DDS discovery
/// does not carry the history, so a remote endpoint's is UNKNOWN, as rmw reports it.
fn endpoint_text(e: &graph::Endpoint) -> String {
    let q = &e.qos;
    let duration = |d: Option<i64>| d.map_or("Infinite".into(), |ns| format!("{ns} nanoseconds"));
    let reliability = match q.reliable {
        Some(true) => "RELIABLE",
        Some(false) => "BEST_EFFORT",
        None => "UNKNOWN",
    };
    let durability = if q.transient_local {
        "TRANSIENT_LOCAL"
    } else {
        "VOLATILE"
    };
    let gid = e
        .gid
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect::<Vec<_>>()
        .join(".");
    [
        format!("Node name: {}", e.node_name),
        format!("Node namespace: {}", e.node_namespace),
        format!("Topic type: {}", e.type_name),
        "Topic type hash: UNKNOWN".into(),
        format!(
            "Endpoint type: {}",
            if e.publisher {
                "PUBLISHER"
            } else {
                "SUBSCRIPTION"
            }
        ),
        format!("GID: {gid}"),
        "QoS profile:".into(),
        format!("  Reliability: {reliability}"),
        "  History (Depth): UNKNOWN".into(),
        format!("  Durability: {durability}"),
        format!("  Lifespan: {}", duration(q.lifespan_ns)),
        format!("  Deadline: {}", duration(q.deadline_ns)),
        format!("  Liveliness: {}", q.liveliness),
        format!(
            "  Liveliness lease duration: {}",
            duration(q.liveliness_lease_ns)
        ),
    ]
    .join("\n")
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
fn subscribe(
    node: &mut RosNode<()>,
    topic: &str,
    d: Discovery,
) -> Result<(String, RawSubscription)> {
    let info = wait_for_publisher(node, topic, d)?;
    let ty = info.types.first().cloned().context("topic has no type")?;
    let sub = RawSubscription::new(
        &twinloop_runtime::shared_context()?,
        topic,
        &ty,
        &info.compatible_qos(),
    )?;
    node.ros_node().register_reader(sub.gid());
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
    let node = cli_node(args)?;
    let me = node.fully_qualified_name();
    let ctx = twinloop_runtime::shared_context()?;
    match cmd {
        NodeCommand::List { discovery } => {
            let wait = Duration::from_secs_f64(discovery.spin_time_s.max(0.0));
            for n in graph::node_names(&ctx, wait, || node.ok())?
                .into_iter()
                .filter(|n| *n != me)
            {
                println!("{n}");
            }
        }
        NodeCommand::Info {
            node_name,
            discovery,
        } => {
            let want = if node_name.starts_with('/') {
                node_name.clone()
            } else {
                format!("/{node_name}")
            };
            // Looks until the node appears (discovery of a busy peer can take seconds) or
            // spin-time runs out, at least 10 s.
            let until = Instant::now() + Duration::from_secs_f64(discovery.spin_time_s.max(10.0));
            let info = loop {
                let infos = graph::node_infos(&ctx, Duration::from_secs(1), || node.ok())?;
                if let Some(info) = infos.into_iter().find(|i| i.name == want) {
                    break info;
                }
                if Instant::now() >= until || !node.ok() {
                    bail!("Unable to find node '{want}'");
                }
            };
            println!("{}", info.name);
            for (title, list) in [
                ("Subscribers", &info.subscribers),
                ("Publishers", &info.publishers),
                ("Service Servers", &info.service_servers),
                ("Service Clients", &info.service_clients),
                ("Action Servers", &info.action_servers),
                ("Action Clients", &info.action_clients),
            ] {
                println!("  {title}:");
                for (name, ty) in list {
                    println!("    {name}: {ty}");
                }
            }
        }
    }
    Ok(())
}

/// A request or response body already in CDR (dynamic::encode's bytes after the 4-byte
/// header), passed through ros2-client's service wrappers byte for byte: serialized as a
/// tuple of bytes (no length prefix), read back as every byte there is.
#[derive(Clone, Debug)]
pub(crate) struct RawBody(pub Vec<u8>);

impl ros2_client::Message for RawBody {}

impl serde::Serialize for RawBody {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeTuple;
        let mut t = s.serialize_tuple(self.0.len())?;
        for b in &self.0 {
            t.serialize_element(b)?;
        }
        t.end()
    }
}

impl<'de> serde::Deserialize<'de> for RawBody {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct Bytes;
        impl<'de> serde::de::Visitor<'de> for Bytes {
            type Value = RawBody;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("CDR bytes")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> std::result::Result<RawBody, A::Error> {
                let mut out = vec![];
                // The end of the input ends the body.
                while let Ok(Some(b)) = seq.next_element::<u8>() {
                    out.push(b);
                }
                Ok(RawBody(out))
            }
        }
        d.deserialize_tuple(usize::MAX, Bytes)
    }
}

/// `service call`: ros2's output (`requester: making request: ...`, `response:` and the
/// response's Python repr).
fn call_service(
    node: &mut RosNode<()>,
    name: &str,
    ty: &str,
    values: &str,
    rate: Option<f64>,
    timeout_s: f64,
) -> Result<()> {
    let parts: Vec<&str> = ty.split('/').collect();
    let (pkg, short) = match parts.as_slice() {
        [pkg, "srv", t] | [pkg, t] => (*pkg, *t),
        _ => bail!("The passed service type is invalid: {ty} (want pkg/srv/Type)"),
    };
    let (req_ty, resp_ty) = (
        format!("{pkg}/srv/{short}_Request"),
        format!("{pkg}/srv/{short}_Response"),
    );
    let defs = Definitions::builtin();
    if !defs.contains(&req_ty) || !defs.contains(&resp_ty) {
        bail!("twinloop has no definition of {pkg}/srv/{short}; it calls std_srvs and rosbag2_interfaces services");
    }
    let yaml: serde_yaml::Value =
        serde_yaml::from_str(values).context("the values are not YAML")?;
    let request =
        dynamic::from_yaml(&defs, &req_ty, &yaml, 0).context("Failed to populate field")?;
    let body = dynamic::encode(&defs, &req_ty, &request).context("Failed to populate field")?;
    let service = node.resolve(name);
    let n = ros2_client::Name::parse(&service)
        .map_err(|e| anyhow::anyhow!("bad service name {service}: {e:?}"))?;
    let q = twinloop_runtime::qos::services();
    let client = node
        .ros_node()
        .create_client::<RawBody, RawBody>(
            ros2_client::ServiceMapping::Enhanced,
            &n,
            &ros2_client::ServiceTypeName::new(pkg, short),
            q.clone(),
            q,
        )
        .map_err(|e| anyhow::anyhow!("client for {service}: {e:?}"))?;
    let ctx = twinloop_runtime::shared_context()?;
    let mut said = false;
    while !graph::services(&ctx).iter().any(|(s, _)| *s == service) {
        if !said {
            println!("waiting for service to become available...");
            said = true;
        }
        if !node.ok() {
            return Ok(());
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    loop {
        println!(
            "requester: making request: {}\n",
            py_repr(&defs, &req_ty, &request)
        );
        let until = Instant::now() + Duration::from_secs_f64(timeout_s.max(0.0));
        let (mut ids, mut next_send) = (vec![], Instant::now());
        let reply = loop {
            if !node.ok() {
                return Ok(());
            }
            if Instant::now() >= until {
                bail!("no response from {service} within {timeout_s} s");
            }
            // Sent again each second: a request written before the server matched this client is lost.
            if Instant::now() >= next_send {
                if let Ok(id) = client.send_request(RawBody(body[4..].to_vec())) {
                    ids.push(id);
                }
                next_send = Instant::now() + Duration::from_secs(1);
            }
            if let Ok(Some((id, RawBody(bytes)))) = client.receive_response() {
                if ids.contains(&id) {
                    break bytes;
                }
            }
            std::thread::sleep(Duration::from_millis(5));
        };
        let mut payload = twinloop_msgs::cdr::CDR_LE_HEADER.to_vec();
        payload.extend_from_slice(&reply);
        let response =
            dynamic::decode(&defs, &resp_ty, &payload).context("the response does not decode")?;
        println!("response:\n{}\n", py_repr(&defs, &resp_ty, &response));
        match rate {
            Some(hz) if hz > 0.0 => std::thread::sleep(Duration::from_secs_f64(1.0 / hz)),
            _ => return Ok(()),
        }
    }
}

pub fn run_service(cmd: ServiceCommand, args: RosArgs) -> Result<()> {
    let mut node = cli_node(args)?;
    if let ServiceCommand::Call {
        service_name,
        service_type,
        values,
        rate,
        timeout,
    } = &cmd
    {
        return call_service(
            &mut node,
            service_name,
            service_type,
            values,
            *rate,
            *timeout,
        );
    }
    let ctx = twinloop_runtime::shared_context()?;
    type Found<'a> = &'a dyn Fn(&[(String, String)]) -> bool;
    let listed = |d: Discovery, done: Found| {
        let deadline = Instant::now() + Duration::from_secs_f64(d.spin_time_s.max(0.0));
        loop {
            let found = graph::services(&ctx);
            if done(&found) || Instant::now() >= deadline || !node.ok() {
                return found;
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    };
    match cmd {
        ServiceCommand::List {
            show_types,
            discovery,
        } => {
            for (name, ty) in listed(discovery, &|_| false) {
                if show_types {
                    println!("{name} [{ty}]");
                } else {
                    println!("{name}");
                }
            }
        }
        ServiceCommand::Type {
            service_name,
            discovery,
        } => {
            let name = node.resolve(&service_name);
            let found = listed(discovery, &|s| s.iter().any(|(n, _)| *n == name));
            let types: Vec<&String> = found
                .iter()
                .filter(|(n, _)| *n == name)
                .map(|(_, t)| t)
                .collect();
            if types.is_empty() {
                bail!("Unknown service '{name}'");
            }
            for t in types {
                println!("{t}");
            }
        }
        ServiceCommand::Call { .. } => {} // called above: it needs the node mutably
        ServiceCommand::Find {
            service_type,
            count_services,
            discovery,
        } => {
            // `std_srvs/srv/Trigger` or `std_srvs/Trigger`: package and name.
            let short = |t: &str| {
                let parts: Vec<&str> = t.split('/').collect();
                (
                    parts.first().map(|p| p.to_string()),
                    parts.last().map(|p| p.to_string()),
                )
            };
            let want = short(&service_type);
            let names: Vec<String> = listed(discovery, &|_| false)
                .into_iter()
                .filter(|(_, t)| short(t) == want)
                .map(|(n, _)| n)
                .collect();
            if count_services {
                println!("{}", names.len());
            } else {
                for n in names {
                    println!("{n}");
                }
            }
        }
    }
    Ok(())
}
