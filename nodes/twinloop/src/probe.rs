//! `twinloop probe`: a diagnostic node that exercises the runtime the way every twinloop node
//! uses it. It publishes `chatter` (std_msgs/String) at `rate_hz`, relays each message type
//! from `relay_in/<pkg>/<Type>` to `relay_out/<pkg>/<Type>` through the typed decoder and
//! encoder, publishes its clock on `~/now`, serves `~/trigger` (std_srvs/Trigger) and `set_enabled` (std_srvs/SetBool), and can
//! call a Trigger service. The interop tests drive it from rclpy.

use anyhow::Result;
use clap::Args;
use serde::{Deserialize, Serialize};
use std::time::Instant;
use twinloop_msgs::*;
use twinloop_runtime::{qos, NodeConfig, Publisher, RosArgs, RosNode, Subscription};

#[derive(Args)]
pub struct ProbeArgs {
    /// Call this std_srvs/Trigger service once it appears, and print the answer.
    #[arg(long)]
    call_trigger: Option<String>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProbeConfig {
    /// How often `chatter` is published.
    pub rate_hz: f64,
    /// Put into every `chatter` message.
    pub label: String,
    pub gains: Vec<f64>,
    pub limits: Limits,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Limits {
    pub max_vel_rad_s: f64,
}

impl Default for ProbeConfig {
    fn default() -> Self {
        ProbeConfig {
            rate_hz: 10.0,
            label: "probe".into(),
            gains: vec![1.0, 2.0],
            limits: Limits::default(),
        }
    }
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_vel_rad_s: 2.175,
        }
    }
}

impl NodeConfig for ProbeConfig {
    fn validate(&self) -> Result<(), String> {
        if !(self.rate_hz > 0.0 && self.rate_hz <= 1000.0) {
            return Err(format!(
                "rate_hz must be in (0, 1000], got {}",
                self.rate_hz
            ));
        }
        if !(self.limits.max_vel_rad_s > 0.0 && self.limits.max_vel_rad_s.is_finite()) {
            return Err(format!(
                "limits.max_vel_rad_s must be positive, got {}",
                self.limits.max_vel_rad_s
            ));
        }
        Ok(())
    }
}

trait Relay {
    fn pump(&self) -> usize;
}

struct TypedRelay<M: RosMessage> {
    sub: Subscription<M>,
    publ: Publisher<M>,
}

impl<M: RosMessage> Relay for TypedRelay<M> {
    fn pump(&self) -> usize {
        let mut n = 0;
        while let Ok(Some((msg, _))) = self.sub.take() {
            let _ = self.publ.publish(msg);
            n += 1;
        }
        n
    }
}

struct NoRelay;

impl Relay for NoRelay {
    fn pump(&self) -> usize {
        0
    }
}

fn relay<M: RosMessage>(node: &mut RosNode<ProbeConfig>) -> Result<Box<dyn Relay>> {
    if M::TYPE_NAME.contains("/action/") {
        return Ok(Box::new(NoRelay));
    }
    let short = M::TYPE_NAME.replace("/msg/", "/").replace("/srv/", "/");
    let sub = node.subscription::<M>(&format!("relay_in/{short}"), qos::reliable())?;
    let publ = node.publisher::<M>(&format!("relay_out/{short}"), qos::reliable())?;
    Ok(Box::new(TypedRelay { sub, publ }))
}

macro_rules! relays {
    ($node:expr, $($t:ty),*) => { vec![$(relay::<$t>($node)?),*] };
}

pub fn run(args: ProbeArgs, ros_args: RosArgs) -> Result<()> {
    let mut node: RosNode<ProbeConfig> = RosNode::new("probe", ros_args, ProbeConfig::default())?;
    let chatter = node.publisher::<StringMsg>("chatter", qos::reliable())?;
    // The node's clock (sim time under use_sim_time), so tests can see what it reads.
    let now_pub = node.publisher::<Time>("~/now", qos::reliable())?;
    let relays: Vec<Box<dyn Relay>> = twinloop_msgs::with_message_types!(relays!(&mut node,));
    let trigger = node.server::<Trigger>("~/trigger")?;
    let set_enabled = node.server::<SetBool>("set_enabled")?;
    let mut client = match &args.call_trigger {
        Some(name) => Some(node.client::<Trigger>(name)?),
        None => None,
    };
    let mut pending_call = None;
    let mut enabled = true;
    let (mut triggers, mut sent) = (0u64, 0u64);
    node.log.info(&format!(
        "probe up as {} (sim time: {})",
        node.fully_qualified_name(),
        node.clock.is_sim()
    ));
    println!("READY {}", node.fully_qualified_name());
    let mut next_chatter = Instant::now();
    let mut next_call = Instant::now();
    while node.ok() {
        let cfg = node.params.get();
        if Instant::now() >= next_chatter {
            next_chatter += std::time::Duration::from_secs_f64(1.0 / cfg.rate_hz);
            if enabled {
                sent += 1;
                let _ = chatter.publish(StringMsg {
                    data: format!("{} {sent}", cfg.label),
                });
            }
            let _ = now_pub.publish(Time::from_nanos(node.now_ns()));
        }
        for r in &relays {
            r.pump();
        }
        while let Ok(Some((id, _req))) = trigger.receive_request() {
            triggers += 1;
            node.log.info(&format!("trigger #{triggers} served"));
            let _ = trigger.send_response(
                id,
                TriggerResponse {
                    success: true,
                    message: format!("trigger #{triggers} from {}", cfg.label),
                },
            );
        }
        while let Ok(Some((id, req))) = set_enabled.receive_request() {
            enabled = req.data;
            let _ = set_enabled.send_response(
                id,
                SetBoolResponse {
                    success: true,
                    message: format!("enabled={enabled}"),
                },
            );
        }
        let mut answered = false;
        if let Some(c) = &client {
            // Service discovery has no "ready" signal we can poll cheaply: resend until answered.
            if pending_call.is_none() || Instant::now() >= next_call {
                if let Ok(id) = c.send_request(TriggerRequest::default()) {
                    pending_call = Some(id);
                }
                next_call = Instant::now() + std::time::Duration::from_millis(500);
            }
            if let Ok(Some((_, resp))) = c.receive_response() {
                println!(
                    "CALL_RESULT success={} message={}",
                    resp.success, resp.message
                );
                node.log
                    .info(&format!("trigger call answered: {}", resp.message));
                answered = true;
            }
        }
        if answered {
            client = None; // one call per run; the node keeps serving until stopped
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    node.log.info("probe shutting down");
    Ok(())
}
