#![no_main]
// The exr parser (probelight_fuzz_entries::Target::Exr).
libfuzzer_sys::fuzz_target!(|data: &[u8]| probelight_fuzz_entries::Target::Exr.run(data));
