//! Robustness of the checker: every checker fixture, mutated (byte flips, truncations, deletions,
//! duplicated lines), must parse and check without a panic, and every diagnostic must point into
//! its file.

use rapidvc::rapid::ast::FileId;
use rapidvc::rapid::check::check_program;
use rapidvc::rapid::parser::parse_unit;

/// A small deterministic generator (xorshift64*), so failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn mutate(text: &str, rng: &mut Rng) -> String {
    let mut bytes = text.as_bytes().to_vec();
    match rng.below(4) {
        0 => {
            let i = rng.below(bytes.len());
            // Printable replacements keep the text valid UTF-8 and exercise the checker, not the decoder.
            let pool = b"[],;:=\\{}()+-*/<>\"!%?.0123456789aZ \n";
            bytes[i] = pool[rng.below(pool.len())];
        }
        1 => bytes.truncate(rng.below(bytes.len())),
        2 => {
            let a = rng.below(bytes.len());
            let b = (a + 1 + rng.below(20)).min(bytes.len());
            bytes.drain(a..b);
        }
        _ => {
            let lines: Vec<&str> = text.lines().collect();
            let i = rng.below(lines.len());
            let mut out: Vec<&str> = lines.clone();
            out.insert(i, lines[rng.below(lines.len())]);
            return out.join("\n");
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

#[test]
fn mutated_fixtures_never_panic_and_locate_every_diagnostic() {
    let mut paths: Vec<_> = std::fs::read_dir("tests/fixtures/check")
        .expect("fixtures")
        .chain(std::fs::read_dir("tests/fixtures/check/ok").expect("ok fixtures"))
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "mod"))
        .collect();
    paths.sort();
    assert!(paths.len() > 30);
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    let mut checked = 0;
    for path in &paths {
        let text = std::fs::read_to_string(path).expect("fixture text");
        for _ in 0..25 {
            let m = mutate(&text, &mut rng);
            let (unit, mut diags) = parse_unit(FileId(0), &m);
            let (_, check_diags) = check_program(std::slice::from_ref(&unit));
            diags.extend(check_diags);
            for d in &diags {
                assert!(
                    d.span.start <= d.span.end && d.span.end as usize <= m.len(),
                    "{}: diagnostic {} outside the text: {:?}\n{m}",
                    path.display(),
                    d.code,
                    d.span
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= 750);
}
