#![no_main]
// The server_client parser (probelight_fuzz_entries::Target::ServerClient).
libfuzzer_sys::fuzz_target!(|data: &[u8]| probelight_fuzz_entries::Target::ServerClient.run(data));
