//! `twinloop param list|get|set|describe|dump|load`: ros2 param's verbs, flags and output,
//! through the rcl_interfaces parameter services every ROS 2 node serves.

use anyhow::{bail, Context as _, Result};
use clap::Subcommand;
use ros2_client::parameters::raw;
use ros2_client::rcl_interfaces::*;
use ros2_client::{Client, Name, ParameterValue, ServiceMapping, ServiceTypeName};
use std::time::{Duration, Instant};
use twinloop_runtime::params::{params_file_overrides, parse_cli_value};
use twinloop_runtime::{RosArgs, RosNode};

#[derive(Subcommand)]
pub enum ParamCommand {
    /// List a node's parameters (every node's, without NODE).
    List {
        node_name: Option<String>,
        /// Only names matching this regular expression.
        #[arg(long)]
        filter: Option<String>,
        /// Only names with these prefixes.
        #[arg(long, num_args = 1..)]
        param_prefixes: Vec<String>,
        /// Print each parameter's type.
        #[arg(long)]
        param_type: bool,
        #[command(flatten)]
        wait: Wait,
    },
    /// Print a parameter's value.
    Get {
        node_name: String,
        parameter_name: String,
        /// Print the value only.
        #[arg(long)]
        hide_type: bool,
        #[command(flatten)]
        wait: Wait,
    },
    /// Set a parameter (the value is read as YAML: `true`, `3`, `0.5`, `[1, 2]`, text).
    Set {
        node_name: String,
        parameter_name: String,
        #[arg(allow_negative_numbers = true)]
        value: String,
        #[command(flatten)]
        wait: Wait,
    },
    /// Print parameters' descriptions: type, description, constraints, read-only.
    Describe {
        node_name: String,
        #[arg(required = true)]
        parameter_names: Vec<String>,
        #[command(flatten)]
        wait: Wait,
    },
    /// Print a node's parameters as a params file (`--params-file`, `param load`).
    Dump {
        node_name: String,
        #[command(flatten)]
        wait: Wait,
    },
    /// Set a node's parameters from a params file.
    Load {
        node_name: String,
        parameter_file: String,
        /// Leave the file's `/**` section out.
        #[arg(long)]
        no_use_wildcard: bool,
        #[command(flatten)]
        wait: Wait,
    },
}

#[derive(clap::Args, Clone, Copy)]
pub struct Wait {
    /// Seconds to wait for the node's parameter services.
    #[arg(long, default_value_t = 5.0)]
    timeout: f64,
}

/// ros2's absolute node name: `talker` is `/talker`.
fn absolute(node: &str) -> String {
    if node.starts_with('/') {
        node.to_string()
    } else {
        format!("/{node}")
    }
}

struct Services<'a> {
    node: &'a mut RosNode<()>,
    target: String,
    timeout: Duration,
}

impl Services<'_> {
    fn client<Req: ros2_client::Message + Clone + 'static, Resp: ros2_client::Message + 'static>(
        &mut self,
        service: &str,
        ty: &str,
    ) -> Result<Client<Req, Resp>> {
        let name = Name::parse(&format!("{}/{service}", self.target))
            .map_err(|e| anyhow::anyhow!("bad node name {}: {e:?}", self.target))?;
        // rclcpp's and rclpy's parameter services: reliable, volatile.
        let q = twinloop_runtime::qos::services();
        self.node
            .ros_node()
            .create_client(
                ServiceMapping::Enhanced,
                &name,
                &ServiceTypeName::new("rcl_interfaces", ty),
                q.clone(),
                q,
            )
            .map_err(|e| anyhow::anyhow!("{ty} client: {e:?}"))
    }

    /// One call, sent again each second until answered (a request sent before discovery
    /// matched the server is lost).
    fn call<Req, Resp>(&mut self, service: &str, ty: &str, req: Req) -> Result<Resp>
    where
        Req: ros2_client::Message + Clone + 'static,
        Resp: ros2_client::Message + 'static,
    {
        let client = self.client::<Req, Resp>(service, ty)?;
        let until = Instant::now() + self.timeout;
        let (mut ids, mut next_send) = (vec![], Instant::now());
        while self.node.ok() && Instant::now() < until {
            if Instant::now() >= next_send {
                if let Ok(id) = client.send_request(req.clone()) {
                    ids.push(id);
                }
                next_send = Instant::now() + Duration::from_secs(1);
            }
            while let Ok(Some((id, resp))) = client.receive_response() {
                if ids.contains(&id) {
                    return Ok(resp);
                }
            }
            std::thread::sleep(Duration::from_millis(10));
        }
        bail!(
            "Wait for service timed out waiting for parameter services for node {}",
            self.target
        )
    }

    fn list(&mut self, prefixes: Vec<String>) -> Result<Vec<String>> {
        let r: ListParametersResponse = self.call(
            "list_parameters",
            "ListParameters",
            ListParametersRequest { prefixes, depth: 0 },
        )?;
        let mut names = r.result.names;
        names.sort();
        Ok(names)
    }

    fn get(&mut self, names: Vec<String>) -> Result<Vec<ParameterValue>> {
        let r: GetParametersResponse = self.call(
            "get_parameters",
            "GetParameters",
            GetParametersRequest { names },
        )?;
        Ok(r.values.into_iter().map(ParameterValue::from).collect())
    }

    fn describe(&mut self, names: Vec<String>) -> Result<Vec<raw::ParameterDescriptor>> {
        let r: DescribeParametersResponse = self.call(
            "describe_parameters",
            "DescribeParameters",
            DescribeParametersRequest { names },
        )?;
        Ok(r.values)
    }

    fn set(
        &mut self,
        params: Vec<(String, ParameterValue)>,
    ) -> Result<Vec<raw::SetParametersResult>> {
        let parameter = params
            .into_iter()
            .map(|(name, v)| raw::Parameter {
                name,
                value: v.into(),
            })
            .collect();
        let r: SetParametersResponse = self.call(
            "set_parameters",
            "SetParameters",
            SetParametersRequest { parameter },
        )?;
        Ok(r.results)
    }
}

/// rcl_interfaces/ParameterType's names, as ros2 param prints them.
fn type_name(t: u8) -> &'static str {
    match t {
        1 => "boolean",
        2 => "integer",
        3 => "double",
        4 => "string",
        5 => "byte array",
        6 => "boolean array",
        7 => "integer array",
        8 => "double array",
        9 => "string array",
        _ => "not set",
    }
}

fn py_float(f: f64) -> String {
    match f {
        f if f.is_nan() => "nan".into(),
        f if f.is_infinite() => if f > 0.0 { "inf" } else { "-inf" }.into(),
        f => format!("{f:?}"),
    }
}

fn py_list<T>(items: &[T], f: impl Fn(&T) -> String) -> String {
    format!("[{}]", items.iter().map(f).collect::<Vec<_>>().join(", "))
}

fn py_bool(b: bool) -> String {
    if b { "True" } else { "False" }.into()
}

/// `param get`'s label and value (Python's print of it).
fn labelled(v: &ParameterValue) -> (&'static str, Option<String>) {
    use ParameterValue as P;
    match v {
        P::NotSet => ("Parameter not set.", None),
        P::Boolean(b) => ("Boolean value is:", Some(py_bool(*b))),
        P::Integer(i) => ("Integer value is:", Some(i.to_string())),
        P::Double(d) => ("Double value is:", Some(py_float(*d))),
        P::String(s) => ("String value is:", Some(s.clone())),
        P::ByteArray(b) => (
            "Byte values are:",
            Some(py_list(b, |x| format!("b'\\x{x:02x}'"))),
        ),
        P::BooleanArray(b) => ("Boolean values are:", Some(py_list(b, |x| py_bool(*x)))),
        P::IntegerArray(i) => ("Integer values are:", Some(py_list(i, |x| x.to_string()))),
        P::DoubleArray(d) => ("Double values are:", Some(py_list(d, |x| py_float(*x)))),
        P::StringArray(s) => ("String values are:", Some(py_list(s, |x| format!("'{x}'")))),
    }
}

fn to_yaml(v: &ParameterValue) -> serde_yaml::Value {
    use serde_yaml::Value as Y;
    use ParameterValue as P;
    let seq = |items: Vec<Y>| Y::Sequence(items);
    match v {
        P::NotSet => Y::Null,
        P::Boolean(b) => Y::Bool(*b),
        P::Integer(i) => Y::Number((*i).into()),
        P::Double(d) => Y::Number((*d).into()),
        P::String(s) => Y::String(s.clone()),
        P::ByteArray(b) => seq(b.iter().map(|x| Y::Number((*x as u64).into())).collect()),
        P::BooleanArray(b) => seq(b.iter().map(|x| Y::Bool(*x)).collect()),
        P::IntegerArray(i) => seq(i.iter().map(|x| Y::Number((*x).into())).collect()),
        P::DoubleArray(d) => seq(d.iter().map(|x| Y::Number((*x).into())).collect()),
        P::StringArray(s) => seq(s.iter().map(|x| Y::String(x.clone())).collect()),
    }
}

/// `a.b.c = v` into nested maps, as ros2 param dump writes dotted names.
fn insert(map: &mut serde_yaml::Mapping, name: &str, v: serde_yaml::Value) {
    match name.split_once('.') {
        Some((head, rest)) => {
            let key = serde_yaml::Value::String(head.into());
            if !matches!(map.get(&key), Some(serde_yaml::Value::Mapping(_))) {
                map.insert(key.clone(), serde_yaml::Value::Mapping(Default::default()));
            }
            if let Some(serde_yaml::Value::Mapping(inner)) = map.get_mut(&key) {
                insert(inner, rest, v);
            }
        }
        None => {
            map.insert(serde_yaml::Value::String(name.into()), v);
        }
    }
}

fn at<'a>(node: &'a mut RosNode<()>, target: &str, w: Wait) -> Services<'a> {
    Services {
        target: absolute(target),
        timeout: Duration::from_secs_f64(w.timeout.max(0.0)),
        node,
    }
}

pub fn run(cmd: ParamCommand, args: RosArgs) -> Result<()> {
    let name = format!("_twinloop_param_{}", std::process::id());
    let mut node: RosNode<()> = RosNode::new(&name, args, ())?;

    match cmd {
        ParamCommand::List {
            node_name,
            filter,
            param_prefixes,
            param_type,
            wait,
        } => {
            let filter = filter
                .map(|f| {
                    regex::Regex::new(&format!("^(?:{f})")).with_context(|| format!("--filter {f}"))
                })
                .transpose()?;
            let targets = match &node_name {
                Some(n) => vec![absolute(n)],
                None => {
                    let me = node.fully_qualified_name();
                    let ctx = twinloop_runtime::shared_context()?;
                    twinloop_runtime::graph::node_names(&ctx, Duration::from_secs(2), || node.ok())?
                        .into_iter()
                        .filter(|n| *n != me)
                        .collect()
                }
            };
            for target in targets {
                let mut s = at(&mut node, &target, wait);
                let names: Vec<String> = match s.list(param_prefixes.clone()) {
                    Ok(n) => n
                        .into_iter()
                        .filter(|n| filter.as_ref().is_none_or(|f| f.is_match(n)))
                        .collect(),
                    Err(e) if node_name.is_none() => {
                        println!("{e}");
                        continue;
                    }
                    Err(e) => return Err(e),
                };
                if node_name.is_none() && !names.is_empty() {
                    println!("{target}:");
                }
                let types: Vec<u8> = match param_type {
                    true => s
                        .describe(names.clone())?
                        .into_iter()
                        .map(|d| d.r#type)
                        .collect(),
                    false => vec![],
                };
                for (i, n) in names.iter().enumerate() {
                    match types.get(i) {
                        Some(t) => println!("  {n} (type: {})", type_name(*t)),
                        None => println!("  {n}"),
                    }
                }
            }
            Ok(())
        }
        ParamCommand::Get {
            node_name,
            parameter_name,
            hide_type,
            wait,
        } => {
            let values = at(&mut node, &node_name, wait).get(vec![parameter_name])?;
            let Some(v) = values.first() else {
                bail!("Parameter not set");
            };
            match (labelled(v), hide_type) {
                ((_, Some(value)), true) => println!("{value}"),
                ((_, None), true) => println!("None"),
                ((label, Some(value)), false) => println!("{label} {value}"),
                ((label, None), false) => println!("{label}"),
            }
            Ok(())
        }
        ParamCommand::Set {
            node_name,
            parameter_name,
            value,
            wait,
        } => {
            let results = at(&mut node, &node_name, wait)
                .set(vec![(parameter_name, parse_cli_value(&value))])?;
            let r = results.first().context("the node answered no result")?;
            let reason = if r.reason.is_empty() {
                String::new()
            } else {
                format!(": {}", r.reason)
            };
            if r.successful {
                println!("Set parameter successful{reason}");
                Ok(())
            } else {
                bail!("Setting parameter failed{reason}")
            }
        }
        ParamCommand::Describe {
            node_name,
            parameter_names,
            wait,
        } => {
            for d in at(&mut node, &node_name, wait).describe(parameter_names)? {
                println!("Parameter name: {}", d.name);
                println!("  Type: {}", type_name(d.r#type));
                if !d.description.is_empty() {
                    println!("  Description: {}", d.description);
                }
                println!("  Constraints:");
                if d.read_only {
                    println!("    Read only: true");
                }
                if d.dynamic_typing {
                    println!("    Dynamic typing: true");
                }
                for r in &d.integer_range {
                    println!(
                        "    Min value: {}\n    Max value: {}",
                        r.from_value, r.to_value
                    );
                    if r.step != 0 {
                        println!("    Step: {}", r.step);
                    }
                }
                for r in &d.floating_point_range {
                    println!(
                        "    Min value: {}\n    Max value: {}",
                        py_float(r.from_value),
                        py_float(r.to_value)
                    );
                    if r.step != 0.0 {
                        println!("    Step: {}", py_float(r.step));
                    }
                }
                if !d.additional_constraints.is_empty() {
                    println!("    {}", d.additional_constraints);
                }
            }
            Ok(())
        }
        ParamCommand::Dump { node_name, wait } => {
            let mut s = at(&mut node, &node_name, wait);
            let names = s.list(vec![])?;
            let values = s.get(names.clone())?;
            let mut params = serde_yaml::Mapping::new();
            for (n, v) in names.iter().zip(&values) {
                insert(&mut params, n, to_yaml(v));
            }
            let mut section = serde_yaml::Mapping::new();
            section.insert("ros__parameters".into(), serde_yaml::Value::Mapping(params));
            let mut doc = serde_yaml::Mapping::new();
            doc.insert(s.target.clone().into(), serde_yaml::Value::Mapping(section));
            println!("{}", serde_yaml::to_string(&doc)?);
            Ok(())
        }
        ParamCommand::Load {
            node_name,
            parameter_file,
            no_use_wildcard,
            wait,
        } => {
            let mut s = at(&mut node, &node_name, wait);
            let params: Vec<(String, ParameterValue)> =
                params_file_overrides(&parameter_file, &s.target)?
                    .into_iter()
                    .filter(|(_, _, wildcard)| !(no_use_wildcard && *wildcard))
                    .map(|(n, v, _)| (n, v))
                    .collect();
            if params.is_empty() {
                bail!("{parameter_file} has no parameters for {}", s.target);
            }
            let names: Vec<String> = params.iter().map(|(n, _)| n.clone()).collect();
            let results = s.set(params)?;
            let mut failed = 0;
            for (n, r) in names.iter().zip(&results) {
                let reason = if r.reason.is_empty() {
                    String::new()
                } else {
                    format!(": {}", r.reason)
                };
                if r.successful {
                    println!("Set parameter {n} successful{reason}");
                } else {
                    failed += 1;
                    eprintln!("Set parameter {n} failed{reason}");
                }
            }
            if failed > 0 {
                bail!("{failed} of {} parameters were not set", names.len());
            }
            Ok(())
        }
    }
}
