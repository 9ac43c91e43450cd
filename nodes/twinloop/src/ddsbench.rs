//! `twinloop dds-bench`: placeholder, being written.

use anyhow::Result;
use clap::Args;
use twinloop_runtime::RosArgs;

#[derive(Args)]
pub struct DdsBenchArgs {}

pub fn run(_args: DdsBenchArgs, _ros: RosArgs) -> Result<()> {
    anyhow::bail!("dds-bench is not implemented yet")
}
