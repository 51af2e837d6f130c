#![no_main]
// The prt parser (probelight_fuzz_entries::Target::Prt).
libfuzzer_sys::fuzz_target!(|data: &[u8]| probelight_fuzz_entries::Target::Prt.run(data));
