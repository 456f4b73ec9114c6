//! The MiniProfRail profile reader on any bytes (docs/fuzzing.md).
#![no_main]

use libfuzzer_sys::fuzz_target;
use wheelrail_profile::Format;

fuzz_target!(|data: &[u8]| {
    let _ = wheelrail_fuzz::profile::check(data, Format::MiniProfRail);
});
