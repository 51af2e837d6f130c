#![no_main]
// The raw parser (probelight_fuzz_entries::Target::Raw).
libfuzzer_sys::fuzz_target!(|data: &[u8]| probelight_fuzz_entries::Target::Raw.run(data));
