//! A small strict JSON reader (RFC 8259) producing `serde_json::Value`.
//!
//! Why not `serde_json::from_str`: without its `float_roundtrip` feature serde_json may parse
//! a decimal one unit in the last place away from the nearest double, which would break the
//! exact `to_json`/`from_json` round trip; and it silently keeps the last of duplicate object
//! keys, which would hide a typo. This reader parses numbers with Rust's correctly rounded
//! `str::parse::<f64>`, rejects duplicate keys, and limits nesting depth so that no input can
//! exhaust the stack.

use serde_json::{Map, Number, Value};

/// Deepest nesting of arrays and objects a scene or plan document may have (serde_json's
/// default is the same): JSON text deeper than this is refused, and so is a Python value
/// converted by the bindings.
///
/// ```
/// assert_eq!(footplan_core::scene::MAX_NESTING, 128);
/// ```
pub const MAX_NESTING: usize = 128;

pub(super) fn parse_json(text: &str) -> Result<Value, String> {
    let mut r = Reader { s: text.as_bytes(), i: 0 };
    r.ws();
    let v = r.value(0)?;
    r.ws();
    if r.i < r.s.len() {
        return Err(r.err("trailing characters"));
    }
    Ok(v)
}

struct Reader<'a> {
    s: &'a [u8],
    i: usize,
}

impl Reader<'_> {
    fn err(&self, what: &str) -> String {
        let upto = &self.s[..self.i.min(self.s.len())];
        let line = upto.iter().filter(|&&b| b == b'\n').count() + 1;
        let start = upto.iter().rposition(|&b| b == b'\n').map_or(0, |p| p + 1);
        let column = String::from_utf8_lossy(&upto[start..]).chars().count() + 1;
        format!("{what} at line {line} column {column}")
    }

    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn ws(&mut self) {
        while let Some(b' ' | b'\t' | b'\n' | b'\r') = self.peek() {
            self.i += 1;
        }
    }

    fn eof_or(&self, what: &str) -> String {
        if self.i >= self.s.len() { self.err("unexpected end of input") } else { self.err(what) }
    }

    fn value(&mut self, depth: usize) -> Result<Value, String> {
        match self.peek() {
            None => Err(self.err("unexpected end of input")),
            Some(b'{') => self.object(depth + 1),
            Some(b'[') => self.array(depth + 1),
            Some(b'"') => Ok(Value::String(self.string()?)),
            Some(b'-' | b'0'..=b'9') => self.number(),
            Some(b't') => self.literal("true", Value::Bool(true)),
            Some(b'f') => self.literal("false", Value::Bool(false)),
            Some(b'n') => self.literal("null", Value::Null),
            Some(_) => Err(self.err("expected a JSON value")),
        }
    }

    fn literal(&mut self, word: &str, v: Value) -> Result<Value, String> {
        let w = word.as_bytes();
        if self.s.len() >= self.i + w.len() && &self.s[self.i..self.i + w.len()] == w {
            self.i += w.len();
            Ok(v)
        } else {
            Err(self.eof_or("invalid literal"))
        }
    }

    fn array(&mut self, depth: usize) -> Result<Value, String> {
        if depth > MAX_NESTING {
            return Err(self.err("nesting too deep"));
        }
        self.i += 1;
        let mut out = Vec::new();
        self.ws();
        if self.peek() == Some(b']') {
            self.i += 1;
            return Ok(Value::Array(out));
        }
        loop {
            self.ws();
            out.push(self.value(depth)?);
            self.ws();
            match self.peek() {
                Some(b',') => self.i += 1,
                Some(b']') => {
                    self.i += 1;
                    return Ok(Value::Array(out));
                }
                _ => return Err(self.eof_or("expected `,` or `]`")),
            }
        }
    }

    fn object(&mut self, depth: usize) -> Result<Value, String> {
        if depth > MAX_NESTING {
            return Err(self.err("nesting too deep"));
        }
        self.i += 1;
        let mut out = Map::new();
        self.ws();
        if self.peek() == Some(b'}') {
            self.i += 1;
            return Ok(Value::Object(out));
        }
        loop {
            self.ws();
            if self.peek() != Some(b'"') {
                return Err(self.eof_or("expected a string key"));
            }
            let key_at = self.i;
            let key = self.string()?;
            self.ws();
            if self.peek() != Some(b':') {
                return Err(self.eof_or("expected `:`"));
            }
            self.i += 1;
            self.ws();
            let v = self.value(depth)?;
            if out.contains_key(&key) {
                self.i = key_at;
                let shown: String = key.chars().take(40).collect();
                return Err(self.err(&format!("duplicate key {shown:?}")));
            }
            out.insert(key, v);
            self.ws();
            match self.peek() {
                Some(b',') => self.i += 1,
                Some(b'}') => {
                    self.i += 1;
                    return Ok(Value::Object(out));
                }
                _ => return Err(self.eof_or("expected `,` or `}`")),
            }
        }
    }

    fn hex4(&mut self) -> Result<u32, String> {
        let mut v = 0u32;
        for _ in 0..4 {
            let d = match self.peek() {
                Some(c @ b'0'..=b'9') => c - b'0',
                Some(c @ b'a'..=b'f') => c - b'a' + 10,
                Some(c @ b'A'..=b'F') => c - b'A' + 10,
                _ => return Err(self.eof_or("invalid \\u escape")),
            };
            v = v * 16 + u32::from(d);
            self.i += 1;
        }
        Ok(v)
    }

    fn string(&mut self) -> Result<String, String> {
        self.i += 1; // opening quote
        let mut out: Vec<u8> = Vec::new();
        loop {
            let Some(b) = self.peek() else { return Err(self.err("unexpected end of input in a string")) };
            match b {
                b'"' => {
                    self.i += 1;
                    return String::from_utf8(out).map_err(|_| self.err("invalid UTF-8 in a string"));
                }
                b'\\' => {
                    self.i += 1;
                    let Some(e) = self.peek() else { return Err(self.err("unexpected end of input in a string")) };
                    self.i += 1;
                    let c = match e {
                        b'"' => '"',
                        b'\\' => '\\',
                        b'/' => '/',
                        b'b' => '\u{8}',
                        b'f' => '\u{c}',
                        b'n' => '\n',
                        b'r' => '\r',
                        b't' => '\t',
                        b'u' => {
                            let hi = self.hex4()?;
                            let code = if (0xD800..0xDC00).contains(&hi) {
                                if self.s.get(self.i..self.i + 2) != Some(b"\\u") {
                                    return Err(self.err("lone leading surrogate in a \\u escape"));
                                }
                                self.i += 2;
                                let lo = self.hex4()?;
                                if !(0xDC00..0xE000).contains(&lo) {
                                    return Err(self.err("invalid trailing surrogate in a \\u escape"));
                                }
                                0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00)
                            } else {
                                hi
                            };
                            match char::from_u32(code) {
                                Some(c) => c,
                                None => return Err(self.err("invalid \\u escape (lone surrogate)")),
                            }
                        }
                        _ => {
                            self.i -= 1;
                            return Err(self.err("invalid escape"));
                        }
                    };
                    let mut buf = [0u8; 4];
                    out.extend_from_slice(c.encode_utf8(&mut buf).as_bytes());
                }
                0x00..=0x1f => return Err(self.err("control character in a string")),
                _ => {
                    out.push(b);
                    self.i += 1;
                }
            }
        }
    }

    fn digits(&mut self) -> usize {
        let start = self.i;
        while let Some(b'0'..=b'9') = self.peek() {
            self.i += 1;
        }
        self.i - start
    }

    fn number(&mut self) -> Result<Value, String> {
        let start = self.i;
        if self.peek() == Some(b'-') {
            self.i += 1;
        }
        match self.peek() {
            Some(b'0') => self.i += 1,
            Some(b'1'..=b'9') => {
                self.digits();
            }
            _ => return Err(self.eof_or("invalid number")),
        }
        let mut integer = true;
        if self.peek() == Some(b'.') {
            integer = false;
            self.i += 1;
            if self.digits() == 0 {
                return Err(self.eof_or("invalid number"));
            }
        }
        if let Some(b'e' | b'E') = self.peek() {
            integer = false;
            self.i += 1;
            if let Some(b'+' | b'-') = self.peek() {
                self.i += 1;
            }
            if self.digits() == 0 {
                return Err(self.eof_or("invalid number"));
            }
        }
        // Only ASCII digits and signs were consumed, so this slice is valid UTF-8.
        let text = std::str::from_utf8(&self.s[start..self.i]).map_err(|_| self.err("invalid number"))?;
        if integer {
            if let Ok(u) = text.parse::<u64>() {
                return Ok(Value::Number(Number::from(u)));
            }
            if let Ok(i) = text.parse::<i64>() {
                return Ok(Value::Number(Number::from(i)));
            }
        }
        let f: f64 = text.parse().map_err(|_| self.err("invalid number"))?;
        match Number::from_f64(f) {
            Some(n) if f.is_finite() => Ok(Value::Number(n)),
            _ => {
                self.i = start;
                Err(self.err("number out of range"))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_what_serde_json_accepts() {
        for t in [
            "null",
            " true ",
            "[1, -2, 3.5, -0.0, 1e-7, 1E+3, 18446744073709551615, -9223372036854775808, 18446744073709551616]",
            r#"{"a": {"b": []}, "c": "x\"\\\/\b\f\n\r\t\u00e9\ud83d\ude00"}"#,
            "\"ünï\"",
        ] {
            let mine = parse_json(t).unwrap();
            let theirs: Value = serde_json::from_str(t).unwrap();
            assert_eq!(mine.to_string(), theirs.to_string(), "{t}");
        }
    }

    #[test]
    fn rejects_what_serde_json_rejects() {
        for t in [
            "",
            "[",
            "[1,]",
            "{\"a\" 1}",
            "{\"a\":1,}",
            "01",
            "1.",
            ".5",
            "-",
            "1e",
            "+1",
            "NaN",
            "Infinity",
            "tru",
            "nul",
            "\"abc",
            "\"\\x\"",
            "\"\\ud800\"",
            "\"\\udc00\"",
            "\"a\nb\"",
            "[1] 2",
            "{1: 2}",
            "1e400",
            "-1e400",
            "\"\\u12\"",
        ] {
            assert!(parse_json(t).is_err(), "accepted {t:?}");
            assert!(serde_json::from_str::<Value>(t).is_err(), "serde_json accepted {t:?}");
        }
    }

    #[test]
    fn rejects_duplicate_keys_and_deep_nesting() {
        let e = parse_json("{\"x\": 1,\n \"x\": 2}").unwrap_err();
        assert_eq!(e, "duplicate key \"x\" at line 2 column 2");
        assert!(parse_json(&"[".repeat(129)).unwrap_err().contains("nesting too deep"));
        let ok = format!("{}{}", "[".repeat(128), "]".repeat(128));
        assert!(parse_json(&ok).is_ok());
    }

    #[test]
    fn numbers_are_correctly_rounded() {
        for x in [41.682617194948804f64, -61.413871357043604, 0.1, 5e-324, 1.7976931348623157e308] {
            let v = parse_json(&format!("{x:?}")).unwrap();
            assert_eq!(v.as_f64().unwrap().to_bits(), x.to_bits());
        }
    }

    fn close(a: &Value, b: &Value) -> bool {
        match (a, b) {
            (Value::Number(x), Value::Number(y)) => match (x.as_f64(), y.as_f64()) {
                (Some(x), Some(y)) => x == y || (x - y).abs() <= 4.0 * f64::EPSILON * x.abs().max(y.abs()),
                _ => x == y,
            },
            (Value::Array(x), Value::Array(y)) => x.len() == y.len() && x.iter().zip(y).all(|(a, b)| close(a, b)),
            (Value::Object(x), Value::Object(y)) => {
                x.len() == y.len() && x.iter().zip(y).all(|((ka, a), (kb, b))| ka == kb && close(a, b))
            }
            _ => a == b,
        }
    }

    proptest::proptest! {
        #[test]
        fn agrees_with_serde_json(t in r#"[\[\]{}",:0-9a-z .eE+\-\\]{0,40}"#) {
            let mine = parse_json(&t);
            let theirs = serde_json::from_str::<Value>(&t);
            match (&mine, &theirs) {
                (Ok(a), Ok(b)) => proptest::prop_assert!(close(a, b), "{:?} vs {:?}", a, b),
                (Err(e), Ok(_)) => proptest::prop_assert!(e.contains("duplicate key"), "rejected {:?}: {}", t, e),
                (Ok(a), Err(e)) => proptest::prop_assert!(false, "accepted {:?} as {:?}; serde_json: {}", t, a, e),
                (Err(_), Err(_)) => {}
            }
        }
    }
}
