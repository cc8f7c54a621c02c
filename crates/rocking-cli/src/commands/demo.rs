use crate::args::DemoArgs;
pub fn run(_a: &DemoArgs) -> anyhow::Result<()> { anyhow::bail!("x") }
