//! The fast path for a sketch file's bulk, its samples.
//!
//! RON's reader takes some 2.5 µs a sample (a 64 MiB file in seconds), so
//! [`split`] reads the `points: [...]` lists itself, in one pass of plain
//! number parsing, and leaves RON a small text with each list replaced by
//! a placeholder sample `(0,0,K)`: K says which list goes back into that
//! stroke. The path takes only what is plainly valid: a comment, a raw or
//! byte string, a number it does not read as RON would (`inf`, `NaN`,
//! `1_000`, hex), a value that is not finite, an empty list, time running
//! backward, or anything else unexpected gives `None`, and the file is read
//! by RON whole, which gives the error with its line and column. So the
//! fast path changes how fast a file loads, never what it loads as or what
//! its error says.

use super::Sample;

/// The text with each stroke's sample list replaced by `[(0,0,K)]`, and the
/// lists, K the index; `None` where the general path must read the file.
pub(super) fn split(text: &str) -> Option<(String, Vec<Vec<Sample>>)> {
    let bytes = text.as_bytes();
    if bytes.contains(&b'/') {
        return None;
    }
    let mut reduced = String::with_capacity(4096);
    let mut lists: Vec<Vec<Sample>> = Vec::new();
    let (mut i, mut copied) = (0, 0);
    while i < bytes.len() {
        match bytes[i] {
            b'"' => {
                if i > 0 && is_ident(bytes[i - 1]) {
                    return None; // r"..." or b"...": raw and byte strings
                }
                i = string_end(bytes, i)?;
            }
            b'p' if (i == 0 || !is_ident(bytes[i - 1])) && bytes[i..].starts_with(b"points") => {
                let after = i + b"points".len();
                if bytes.get(after).copied().is_some_and(is_ident) {
                    i = after;
                    continue;
                }
                let colon = skip_ws(bytes, after);
                if bytes.get(colon) != Some(&b':') {
                    return None;
                }
                let open = skip_ws(bytes, colon + 1);
                if bytes.get(open) != Some(&b'[') {
                    return None;
                }
                let (samples, close) = list(bytes, open + 1)?;
                reduced.push_str(&text[copied..open]);
                reduced.push_str(&format!("[(0,0,{})]", lists.len()));
                lists.push(samples);
                i = close + 1;
                copied = i;
            }
            _ => i += 1,
        }
    }
    reduced.push_str(&text[copied..]);
    Some((reduced, lists))
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

fn skip_ws(bytes: &[u8], mut i: usize) -> usize {
    while bytes.get(i).is_some_and(|b| b.is_ascii_whitespace()) {
        i += 1;
    }
    i
}

/// The index past a string's closing quote, `open` its opening one.
fn string_end(bytes: &[u8], open: usize) -> Option<usize> {
    let mut i = open + 1;
    loop {
        match *bytes.get(i)? {
            b'\\' => i += 2,
            b'"' => return Some(i + 1),
            _ => i += 1,
        }
    }
}

/// One number as RON writes a float or an integer: `-?digits(.digits)?
/// ([eE][+-]?digits)?`; its text and the index past it.
fn number(bytes: &[u8], start: usize) -> Option<(&str, usize)> {
    let mut i = start;
    let digits = |i: &mut usize| {
        let from = *i;
        while bytes.get(*i).is_some_and(u8::is_ascii_digit) {
            *i += 1;
        }
        *i > from
    };
    if bytes.get(i) == Some(&b'-') {
        i += 1;
    }
    if !digits(&mut i) {
        return None;
    }
    if bytes.get(i) == Some(&b'.') {
        i += 1;
        digits(&mut i);
    }
    if matches!(bytes.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(bytes.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        if !digits(&mut i) {
            return None;
        }
    }
    if bytes.get(i).copied().is_some_and(is_ident) {
        return None; // `1_000`, `0x1f`, a suffix
    }
    // ASCII digits and signs only, so this is a char boundary.
    Some((std::str::from_utf8(&bytes[start..i]).ok()?, i))
}

/// The samples of a list whose `[` is just before `start`, and the index
/// of its `]`; at least one sample, finite, time never decreasing.
fn list(bytes: &[u8], start: usize) -> Option<(Vec<Sample>, usize)> {
    let mut samples: Vec<Sample> = Vec::new();
    let mut i = skip_ws(bytes, start);
    loop {
        if bytes.get(i) == Some(&b']') {
            break;
        }
        if bytes.get(i) != Some(&b'(') {
            return None;
        }
        let (mut x, mut y, mut t) = (0f32, 0f32, 0f64);
        i += 1;
        for k in 0..3 {
            i = skip_ws(bytes, i);
            let (text, next) = number(bytes, i)?;
            match k {
                0 => x = text.parse().ok()?,
                1 => y = text.parse().ok()?,
                _ => t = text.parse().ok()?,
            }
            i = skip_ws(bytes, next);
            match (k, bytes.get(i)) {
                (0 | 1, Some(b',')) => i += 1,
                (2, Some(b',')) => i = skip_ws(bytes, i + 1),
                (2, Some(b')')) => {}
                _ => return None,
            }
        }
        if bytes.get(i) != Some(&b')') {
            return None;
        }
        let sample = Sample::new(x, y, t);
        if !(x.is_finite() && y.is_finite() && sample.t.is_finite())
            || samples.last().is_some_and(|last| sample.t < last.t)
        {
            return None;
        }
        samples.push(sample);
        i = skip_ws(bytes, i + 1);
        match bytes.get(i) {
            Some(b',') => i = skip_ws(bytes, i + 1),
            Some(b']') => {}
            _ => return None,
        }
    }
    if samples.is_empty() {
        return None;
    }
    samples.shrink_to_fit();
    Some((samples, i))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lists_come_out_and_placeholders_go_in() {
        let text =
            "(a: \"points: [\", points: [(1, 2.5, 3e0), (-4,5,6,) ,], b: (points:[(0.5,0,1)]))";
        let (reduced, lists) = split(text).unwrap();
        assert_eq!(
            reduced,
            "(a: \"points: [\", points: [(0,0,0)], b: (points:[(0,0,1)]))"
        );
        assert_eq!(
            lists,
            vec![
                vec![Sample::new(1.0, 2.5, 3.0), Sample::new(-4.0, 5.0, 6.0)],
                vec![Sample::new(0.5, 0.0, 1.0)]
            ]
        );
    }

    #[test]
    fn anything_unplain_takes_the_general_path() {
        for text in [
            "(points: [(1, 2, 3)]) // a comment",
            "(points: [(NaN, 2, 3)])",
            "(points: [(inf, 2, 3)])",
            "(points: [(1e39, 2, 3)])",
            "(points: [(1_0, 2, 3)])",
            "(points: [(0x10, 2, 3)])",
            "(points: [(1, 2, 3), (1, 2, 2)])",
            "(points: [])",
            "(points: [(1, 2)])",
            "(points: [(1, 2, 3, 4)])",
            "(points: [(1, 2, 3)",
            "(x: r\"points: [(1, 2, 3)]\")",
            "(points: (1, 2, 3))",
        ] {
            assert_eq!(split(text), None, "{text}");
        }
        // Another field named like it is left to RON.
        let (reduced, lists) = split("(xpoints: [(1,2,3)], points_2: 1)").unwrap();
        assert_eq!(reduced, "(xpoints: [(1,2,3)], points_2: 1)");
        assert!(lists.is_empty());
    }
}
