use crate::args::ReportArgs;
pub fn run(_a: &ReportArgs) -> anyhow::Result<()> { anyhow::bail!("x") }
