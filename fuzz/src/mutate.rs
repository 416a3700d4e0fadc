//! Seeded, structure-aware mutation of text inputs: byte edits, splices between corpus entries,
//! numbers swapped for extremes, and deep nesting. No coverage feedback: this driver runs on
//! the stable toolchain; coverage-guided runs use the same targets through cargo-fuzz (see
//! `fuzz/README.md`).

/// A small, fast, seeded generator (xorshift64*): runs are reproducible from the seed alone.
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed (any value; 0 is remapped).
    pub fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// A value in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }

    /// True with probability `1 / n`.
    pub fn one_in(&mut self, n: usize) -> bool {
        self.below(n) == 0
    }
}

/// Numbers that break naive code: extremes, signed zero, denormals, non-numbers.
const NASTY_NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1e308",
    "-1e308",
    "1e-308",
    "4.9e-324",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e999",
    "1e-8",
    "-1e-8",
    "1000000",
    "-1",
    "2147483648",
    "18446744073709551616",
    "0.5",
    "3.1415926",
    "1e6",
];

/// Fragments that open deep or odd structure in JSON and XML.
const NASTY_FRAGMENTS: &[&str] = &[
    "[",
    "{",
    "<a>",
    "</robot>",
    "<robot name=\"x\">",
    "\"",
    "\\u0000",
    ",",
    ":",
    "null",
    "true",
    "]]]]",
    "<!--",
    "<![CDATA[",
    "&amp;",
    "&#0;",
    "\u{feff}",
    "\u{1F600}",
];

/// One mutation of `input`, possibly splicing in a part of `other`.
pub fn mutate(input: &str, other: &str, rng: &mut Rng) -> String {
    let mut bytes = input.as_bytes().to_vec();
    let rounds = 1 + rng.below(4);
    for _ in 0..rounds {
        match rng.below(8) {
            0 if !bytes.is_empty() => {
                let i = rng.below(bytes.len());
                bytes[i] ^= 1 << rng.below(8);
            }
            1 if !bytes.is_empty() => {
                let i = rng.below(bytes.len());
                let n = rng.below(64.min(bytes.len() - i) + 1);
                bytes.drain(i..i + n);
            }
            2 if !bytes.is_empty() => {
                let i = rng.below(bytes.len());
                let n = rng.below(256.min(bytes.len() - i) + 1);
                let copy = bytes[i..i + n].to_vec();
                let at = rng.below(bytes.len() + 1);
                bytes.splice(at..at, copy);
            }
            3 if !other.is_empty() => {
                let o = other.as_bytes();
                let i = rng.below(o.len());
                let n = rng.below(512.min(o.len() - i) + 1);
                let at = rng.below(bytes.len() + 1);
                bytes.splice(at..at, o[i..i + n].iter().copied());
            }
            4 => replace_number(&mut bytes, rng),
            5 => {
                let frag = NASTY_FRAGMENTS[rng.below(NASTY_FRAGMENTS.len())];
                let reps = if rng.one_in(8) { 1 + rng.below(40_000) } else { 1 + rng.below(4) };
                let at = rng.below(bytes.len() + 1);
                bytes.splice(at..at, frag.repeat(reps).into_bytes());
            }
            6 if !bytes.is_empty() => {
                let len = bytes.len();
                bytes.truncate(rng.below(len));
            }
            _ => replace_number(&mut bytes, rng),
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

/// Replaces one number-looking run of bytes by a nasty number.
fn replace_number(bytes: &mut Vec<u8>, rng: &mut Rng) {
    let is_num = |b: u8| b.is_ascii_digit() || b == b'.' || b == b'-' || b == b'e';
    let starts: Vec<usize> =
        (0..bytes.len()).filter(|&i| bytes[i].is_ascii_digit() && (i == 0 || !is_num(bytes[i - 1]))).collect();
    if starts.is_empty() {
        return;
    }
    let mut i = starts[rng.below(starts.len())];
    if i > 0 && bytes[i - 1] == b'-' {
        i -= 1;
    }
    let mut j = i + 1;
    while j < bytes.len() && is_num(bytes[j]) {
        j += 1;
    }
    let n = NASTY_NUMBERS[rng.below(NASTY_NUMBERS.len())];
    bytes.splice(i..j, n.bytes());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_mutants() {
        let (mut a, mut b) = (Rng::new(7), Rng::new(7));
        for _ in 0..100 {
            assert_eq!(mutate("{\"x\": 1.5}", "[2]", &mut a), mutate("{\"x\": 1.5}", "[2]", &mut b));
        }
    }

    #[test]
    fn mutants_differ_from_the_input() {
        let mut rng = Rng::new(1);
        let changed = (0..200)
            .filter(|_| mutate("{\"x\": 1.5, \"y\": [1, 2]}", "", &mut rng) != "{\"x\": 1.5, \"y\": [1, 2]}")
            .count();
        assert!(changed > 150, "{changed}");
    }

    #[test]
    fn numbers_are_replaced() {
        let mut rng = Rng::new(3);
        let mut bytes = b"a 12.5 b".to_vec();
        replace_number(&mut bytes, &mut rng);
        let s = String::from_utf8(bytes).unwrap();
        assert!(!s.contains("12.5") && s.starts_with("a ") && s.ends_with(" b"), "{s}");
    }
}
