#![no_main]
// The ply parser (probelight_fuzz_entries::Target::Ply).
libfuzzer_sys::fuzz_target!(|data: &[u8]| probelight_fuzz_entries::Target::Ply.run(data));
