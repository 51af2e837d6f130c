#![no_main]
// The obj parser (probelight_fuzz_entries::Target::Obj).
libfuzzer_sys::fuzz_target!(|data: &[u8]| probelight_fuzz_entries::Target::Obj.run(data));
