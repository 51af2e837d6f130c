//! Writes the generated seed corpus ([`probelight_fuzz_entries::seeds`])
//! into `fuzz/corpus/<target>/seed-<name>` (or under the directory given as
//! the first argument), the starting corpus of a fuzzing campaign.

use std::path::PathBuf;

fn main() -> std::io::Result<()> {
    let root = std::env::args_os().nth(1).map(PathBuf::from).unwrap_or_else(|| probelight_fuzz_entries::fuzz_dir().join("corpus"));
    let seeds = probelight_fuzz_entries::seeds();
    for (target, name, bytes) in &seeds {
        let dir = root.join(target.name());
        std::fs::create_dir_all(&dir)?;
        std::fs::write(dir.join(format!("seed-{name}")), bytes)?;
    }
    println!("wrote {} seeds under {}", seeds.len(), root.display());
    Ok(())
}
