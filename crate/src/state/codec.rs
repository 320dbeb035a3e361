//! The share link: `key=value&…` after the `#`, read and written exactly as the page's
//! `URLSearchParams` does (application/x-www-form-urlencoded: `+` a space, `%XX` a byte of
//! UTF-8), numbers read as JavaScript's `Number` reads them and written as
//! `String(Number(v.toPrecision(10)))` prints them.

use super::schema::LINK_KEYS;
use super::{PageState, ProfileFit, TrackChoice, Value};

/// A link read into a state, and what of it was not used (one line each, for the page).
#[derive(Clone, Debug, PartialEq)]
pub struct Decoded {
    pub state: PageState,
    pub problems: Vec<String>,
}

/// Reads a share link (with or without its `#`): unknown keys and bad values are listed and
/// ignored, the rest applied. Values are checked in an order where each check sees the values
/// it depends on (the car length first), and those refused are tried again until a pass
/// applies nothing new: a value checked against a default may pass once its partner (fmax for
/// fmin, the length for x_t) is read. `fit` is the profile kept in the browser, if any.
pub fn decode(hash: &str, fit: Option<ProfileFit>) -> Decoded {
    let mut s = PageState::default();
    let mut problems = Vec::new();
    let body = hash.strip_prefix('#').unwrap_or(hash);
    let pairs = form_pairs(body);
    let get = |key: &str| {
        pairs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    };
    for (key, _) in &pairs {
        if !LINK_KEYS.contains(&key.as_str()) {
            problems.push(format!("unknown key “{}” ignored", js_slice(key, 40)));
        }
    }
    let order =
        std::iter::once("length_ft").chain(LINK_KEYS.iter().copied().filter(|&k| k != "length_ft"));
    let mut pending: Vec<&str> = order.filter(|k| get(k).is_some()).collect();
    // The refused values in the order first refused, each with its latest problem.
    let mut rejected: Vec<(&str, String)> = Vec::new();
    let mut applied = true;
    while applied && !pending.is_empty() {
        applied = false;
        let mut next = Vec::new();
        for key in pending {
            let raw = get(key).unwrap_or_default();
            let value = PageState::value_of(key, raw);
            match s.check(key, &value, fit) {
                Err(e) => {
                    let line = format!("{key}={} ignored: {}", js_slice(raw, 40), e.message);
                    match rejected.iter_mut().find(|(k, _)| *k == key) {
                        Some(r) => r.1 = line,
                        None => rejected.push((key, line)),
                    }
                    next.push(key);
                }
                Ok(()) => {
                    s.put(key, value);
                    rejected.retain(|(k, _)| *k != key);
                    applied = true;
                }
            }
        }
        pending = next;
    }
    let linked = get("track").unwrap_or_default();
    let linked_measured = TrackChoice::parse(linked).is_some_and(TrackChoice::is_measured);
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-6 * b.abs();
    match fit {
        Some(f) if s.track.is_measured() && !(same(s.k, f.k) && same(s.n, f.n)) => {
            s.track = TrackChoice::PowerLaw;
            problems.push(format!(
                "track={linked}: the profile kept in this browser is not the one this link was \
                 made with; the link’s fitted K and n are used as K·ν^−n"
            ));
        }
        None if linked_measured => {
            rejected.retain(|(k, _)| *k != "track");
            s.track = TrackChoice::PowerLaw;
            problems.push(format!(
                "track={linked}: this link was made with a measured profile, which a link cannot \
                 carry; it carries the profile’s fitted K and n, used here as K·ν^−n (import the \
                 profile for its whole spectrum)"
            ));
        }
        _ => {}
    }
    problems.extend(rejected.into_iter().map(|(_, line)| line));
    Decoded { state: s, problems }
}

/// The share link of a state (without the `#`): the keys in the page's order, only the values
/// that differ from the paper's.
pub fn encode(s: &PageState) -> String {
    let d = PageState::default();
    let mut out = String::new();
    for key in LINK_KEYS {
        let (Some(v), Some(dv)) = (s.get(key), d.get(key)) else {
            continue;
        };
        if v == dv {
            continue;
        }
        let text = match v {
            Value::Number(x) => js_number_string(to_precision_10(x)),
            Value::Text(t) => t,
        };
        if !out.is_empty() {
            out.push('&');
        }
        form_encode_into(&mut out, key);
        out.push('=');
        form_encode_into(&mut out, &text);
    }
    out
}

/// The name–value pairs of an application/x-www-form-urlencoded string, as `URLSearchParams`
/// reads them: one leading `?` dropped, empty pieces skipped, `+` a space, `%XX` a byte (a `%`
/// without two hex digits kept as it is), the bytes read as UTF-8 (bad sequences become U+FFFD).
pub fn form_pairs(input: &str) -> Vec<(String, String)> {
    let input = input.strip_prefix('?').unwrap_or(input);
    input
        .split('&')
        .filter(|p| !p.is_empty())
        .map(|p| {
            let (name, value) = p.split_once('=').unwrap_or((p, ""));
            (form_decode(name), form_decode(value))
        })
        .collect()
}

fn form_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let hex = |c: u8| (c as char).to_digit(16).map(|d| d as u8);
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'+' => out.push(b' '),
            b'%' => {
                match (
                    b.get(i + 1).and_then(|&c| hex(c)),
                    b.get(i + 2).and_then(|&c| hex(c)),
                ) {
                    (Some(h), Some(l)) => {
                        out.push(h * 16 + l);
                        i += 2;
                    }
                    _ => out.push(b'%'),
                }
            }
            c => out.push(c),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Appends `s` as the application/x-www-form-urlencoded serializer writes it: `*-._`, ASCII
/// letters and digits as they are, a space as `+`, every other byte of UTF-8 as `%XX`.
fn form_encode_into(out: &mut String, s: &str) {
    const HEX: &[u8; 16] = b"0123456789ABCDEF";
    for &c in s.as_bytes() {
        match c {
            b'*' | b'-' | b'.' | b'_' | b'0'..=b'9' | b'A'..=b'Z' | b'a'..=b'z' => {
                out.push(c as char)
            }
            b' ' => out.push('+'),
            _ => {
                out.push('%');
                out.push(HEX[(c >> 4) as usize] as char);
                out.push(HEX[(c & 15) as usize] as char);
            }
        }
    }
}

/// JavaScript's white space and line terminators (what `String.prototype.trim`, `\s` and
/// `Number` skip).
pub(crate) fn is_js_space(c: char) -> bool {
    matches!(
        c,
        '\u{9}' | '\u{a}' | '\u{b}' | '\u{c}' | '\u{d}' | ' ' | '\u{a0}' | '\u{1680}' | '\u{2000}'
            ..='\u{200a}'
                | '\u{2028}'
                | '\u{2029}'
                | '\u{202f}'
                | '\u{205f}'
                | '\u{3000}'
                | '\u{feff}'
    )
}

/// `String.prototype.trim`.
pub(crate) fn js_trim(s: &str) -> &str {
    s.trim_matches(is_js_space)
}

/// `s.slice(0, n)`: the first `n` UTF-16 code units (half a surrogate pair at the cut, which
/// a Rust string cannot hold, becomes U+FFFD as the page would show it).
pub(crate) fn js_slice(s: &str, n: usize) -> String {
    let mut units = 0;
    let mut out = String::new();
    for c in s.chars() {
        let w = c.len_utf16();
        if units + w > n {
            if units < n {
                out.push('\u{fffd}');
            }
            break;
        }
        units += w;
        out.push(c);
    }
    out
}

/// JavaScript's `Number(text)`: white space around it ignored, empty 0, `Infinity` with a sign,
/// `0x`, `0o`, `0b` integers, decimal literals; anything else NaN. In wasm32 it is JavaScript's
/// own (the page's module then holds no float parser; the tests run against both).
pub fn js_number(text: &str) -> f64 {
    #[cfg(target_arch = "wasm32")]
    return wasm_bindgen::JsValue::from_str(text).unchecked_into_f64(); // unary +, which is Number()
    #[cfg(not(target_arch = "wasm32"))]
    rust_number(text)
}

#[cfg(not(target_arch = "wasm32"))]
fn rust_number(text: &str) -> f64 {
    let t = js_trim(text);
    if t.is_empty() {
        return 0.0;
    }
    match t {
        "Infinity" | "+Infinity" => return f64::INFINITY,
        "-Infinity" => return f64::NEG_INFINITY,
        _ => {}
    }
    let radix = match t.get(..2) {
        Some("0x" | "0X") => 16,
        Some("0o" | "0O") => 8,
        Some("0b" | "0B") => 2,
        _ => 10,
    };
    if radix != 10 {
        let digits = &t[2..];
        if digits.is_empty() || !digits.chars().all(|c| c.is_digit(radix)) {
            return f64::NAN;
        }
        return match u128::from_str_radix(digits, radix) {
            Ok(v) => v as f64,
            Err(_) => digits.chars().fold(0.0, |a, c| {
                a * radix as f64 + c.to_digit(radix).unwrap_or(0) as f64
            }),
        };
    }
    if decimal_literal(t) {
        t.parse().unwrap_or(f64::NAN)
    } else {
        f64::NAN
    }
}

/// `[+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?`
#[cfg(not(target_arch = "wasm32"))]
fn decimal_literal(t: &str) -> bool {
    let b = t.as_bytes();
    let mut i = usize::from(matches!(b.first(), Some(b'+' | b'-')));
    let digits = |i: &mut usize| {
        let start = *i;
        while b.get(*i).is_some_and(u8::is_ascii_digit) {
            *i += 1;
        }
        *i - start
    };
    let mut mantissa = digits(&mut i);
    if b.get(i) == Some(&b'.') {
        i += 1;
        mantissa += digits(&mut i);
    }
    if mantissa == 0 {
        return false;
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(b.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        if digits(&mut i) == 0 {
            return false;
        }
    }
    i == b.len()
}

/// `Number(v.toPrecision(10))`: `v` rounded to 10 significant digits, halves away from zero
/// (on the exact binary value, as the specification says). In wasm32 it is JavaScript's own.
pub fn to_precision_10(v: f64) -> f64 {
    #[cfg(target_arch = "wasm32")]
    return match js_sys::Number::from(v).to_precision(10) {
        Ok(text) => wasm_bindgen::JsValue::from(text).unchecked_into_f64(),
        Err(_) => v,
    };
    #[cfg(not(target_arch = "wasm32"))]
    rust_precision_10(v)
}

#[cfg(not(target_arch = "wasm32"))]
fn rust_precision_10(v: f64) -> f64 {
    if !v.is_finite() || v == 0.0 {
        return v;
    }
    // 800 digits hold any double's exact decimal expansion (at most 767 significant digits).
    let exact = format!("{:.799e}", v.abs());
    let (mantissa, exp) = exact.split_once('e').unwrap_or((&exact, "0"));
    let mut exp: i32 = exp.parse().unwrap_or(0);
    let digits: Vec<u8> = mantissa.bytes().filter(u8::is_ascii_digit).collect();
    let mut kept: Vec<u8> = digits[..10].to_vec();
    if digits[10] >= b'5' {
        let mut i = 9;
        loop {
            if kept[i] == b'9' {
                kept[i] = b'0';
                if i == 0 {
                    kept.insert(0, b'1');
                    kept.pop();
                    exp += 1;
                    break;
                }
                i -= 1;
            } else {
                kept[i] += 1;
                break;
            }
        }
    }
    let text = format!(
        "{}{}.{}e{exp}",
        if v < 0.0 { "-" } else { "" },
        kept[0] as char,
        std::str::from_utf8(&kept[1..]).unwrap_or("0")
    );
    text.parse().unwrap_or(v)
}

/// JavaScript's `String(v)` of a number: the shortest digits that read back as `v`, plainly
/// written for 1e-6 ≤ |v| < 1e21, else as `d.ddde±x`. In wasm32 it is JavaScript's own.
pub fn js_number_string(v: f64) -> String {
    #[cfg(target_arch = "wasm32")]
    return js_sys::Number::from(v)
        .to_string_with_radix(10)
        .map_or_else(|_| String::new(), String::from);
    #[cfg(not(target_arch = "wasm32"))]
    rust_number_string(v)
}

#[cfg(not(target_arch = "wasm32"))]
fn rust_number_string(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "Infinity" } else { "-Infinity" }.into();
    }
    if v == 0.0 {
        return "0".into();
    }
    let shortest = format!("{:e}", v.abs());
    let (mantissa, exp) = shortest.split_once('e').unwrap_or((&shortest, "0"));
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    let k = digits.len() as i32;
    let n = exp.parse::<i32>().unwrap_or(0) + 1;
    let body = if k <= n && n <= 21 {
        format!("{digits}{}", "0".repeat((n - k) as usize))
    } else if 0 < n && n <= 21 {
        format!("{}.{}", &digits[..n as usize], &digits[n as usize..])
    } else if -6 < n && n <= 0 {
        format!("0.{}{digits}", "0".repeat((-n) as usize))
    } else {
        let e = n - 1;
        let sign = if e < 0 { '-' } else { '+' };
        if k == 1 {
            format!("{digits}e{sign}{}", e.abs())
        } else {
            format!("{}.{}e{sign}{}", &digits[..1], &digits[1..], e.abs())
        }
    };
    if v < 0.0 {
        format!("-{body}")
    } else {
        body
    }
}
