//! Writes the DFG table embedded in the lighting crate
//! (`src/prefilter/dfg_128.bin`, [`DfgLut::standard`]) from its definition,
//! [`DfgLut::new`] at [`DfgConfig::default`]:
//! `cargo run --profile test -p probelight-lighting --example dfg_table`.
use probelight_lighting::prefilter::dfg::{DfgConfig, DfgLut};

fn main() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/prefilter/dfg_128.bin");
    let lut = DfgLut::new(&DfgConfig::default()).expect("the default configuration is valid");
    let tmp = path.with_extension("bin.tmp");
    std::fs::write(&tmp, lut.to_le_bytes()).and_then(|()| std::fs::rename(&tmp, &path)).unwrap_or_else(|e| {
        eprintln!("writing {}: {e}", path.display());
        std::process::exit(1)
    });
    println!("wrote {} ({}² texels)", path.display(), lut.size());
}
