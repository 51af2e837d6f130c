#![no_main]
// The pfm parser (probelight_fuzz_entries::Target::Pfm).
libfuzzer_sys::fuzz_target!(|data: &[u8]| probelight_fuzz_entries::Target::Pfm.run(data));
