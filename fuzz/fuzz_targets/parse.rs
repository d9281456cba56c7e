//! Fuzzes loading and parsing: arbitrary bytes go through decoding (binary detection, Latin-1,
//! UTF-16) and the parser; nothing may panic and every diagnostic must point inside the file.

#![no_main]

use libfuzzer_sys::fuzz_target;
use rapidvc::rapid::parser::parse_sources;
use rapidvc::rapid::print::print;
use rapidvc::rapid::source::SourceMap;

fuzz_target!(|data: &[u8]| {
    let mut map = SourceMap::new();
    let (_, _) = map.add_bytes("fuzz.mod", data, None);
    let (units, diags) = parse_sources(&map);
    for d in &diags {
        let f = map.file(d.span.file);
        assert!(d.span.start <= d.span.end && d.span.end as usize <= f.text.len());
        let _ = rapidvc::rapid::diag::render_text(d, &map);
    }
    // Whatever parsed must print to text that parses again without errors.
    if diags.iter().all(|d| !d.is_error()) {
        for u in &units {
            let text = print(&u.unit);
            let (again, d2) = rapidvc::rapid::parser::parse_unit(u.file, &text);
            assert!(d2.iter().all(|d| !d.is_error()), "{text}");
            assert_eq!(again, u.unit);
        }
    }
});
