#![no_main]
// The hdr parser (probelight_fuzz_entries::Target::Hdr).
libfuzzer_sys::fuzz_target!(|data: &[u8]| probelight_fuzz_entries::Target::Hdr.run(data));
