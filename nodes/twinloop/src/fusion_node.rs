//! `twinloop fusion`: placeholder, being written.

use anyhow::Result;
use clap::Args;
use twinloop_runtime::RosArgs;

#[derive(Args)]
pub struct FusionArgs {}

pub fn run(_args: FusionArgs, _ros: RosArgs) -> Result<()> {
    anyhow::bail!("twinloop fusion is not implemented yet")
}
