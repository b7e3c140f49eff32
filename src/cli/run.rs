//! `halfcar run` (to be built: issue 4).

use std::path::PathBuf;

/// Arguments of `halfcar run`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scene file (TOML).
    pub scene: PathBuf,
}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`halfcar run` is not built yet (issue 4)")
}
