#![no_main]
// The coeffs_json parser (probelight_fuzz_entries::Target::CoeffsJson).
libfuzzer_sys::fuzz_target!(|data: &[u8]| probelight_fuzz_entries::Target::CoeffsJson.run(data));
