#![no_main]
// The gltf parser (probelight_fuzz_entries::Target::Gltf).
libfuzzer_sys::fuzz_target!(|data: &[u8]| probelight_fuzz_entries::Target::Gltf.run(data));
