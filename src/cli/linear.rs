//! `halfcar linear` and `halfcar frf` (to be built: issue 3).

use std::path::PathBuf;

/// Arguments of `halfcar linear`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scene file (TOML).
    pub scene: PathBuf,
}

/// Arguments of `halfcar frf`.
#[derive(Debug, clap::Args)]
pub struct FrfArgs {
    /// Scene file (TOML).
    pub scene: PathBuf,
}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("`halfcar linear` is not built yet (issue 3)")
}

pub fn run_frf(_args: FrfArgs) -> anyhow::Result<()> {
    anyhow::bail!("`halfcar frf` is not built yet (issue 3)")
}
