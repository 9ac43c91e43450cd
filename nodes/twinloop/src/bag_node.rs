//! `twinloop bag`: placeholder, being written.

use anyhow::Result;
use clap::Args;
use twinloop_runtime::RosArgs;

#[derive(Args)]
pub struct BagArgs {}

pub fn run(_args: BagArgs, _ros: RosArgs) -> Result<()> {
    anyhow::bail!("twinloop bag is not implemented yet")
}
