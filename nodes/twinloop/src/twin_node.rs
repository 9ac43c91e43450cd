//! `twinloop twin`: placeholder, being written.

use anyhow::Result;
use clap::Args;
use twinloop_runtime::RosArgs;

#[derive(Args)]
pub struct TwinArgs {}

pub fn run(_args: TwinArgs, _ros: RosArgs) -> Result<()> {
    anyhow::bail!("twinloop twin is not implemented yet")
}
