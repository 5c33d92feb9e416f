//! MIT-format annotation files (`.atr`, LUDB's `.i`, `.ii`, …): a stream of
//! 16-bit little-endian words, the top 6 bits a code, the low 10 bits the
//! sample interval since the previous annotation, with pseudo-codes for long
//! intervals (SKIP), and for num, sub, chan and aux fields.

use std::path::Path;

use crate::WfdbError;

/// One annotation.
#[derive(Clone, Debug, PartialEq)]
pub struct Annotation {
    /// Sample index (0-based, at the record's sampling frequency).
    pub sample: u64,
    /// Annotation code (1 = N, 5 = V, …).
    pub code: u8,
    /// `subtyp` field.
    pub subtype: i8,
    /// `chan` field.
    pub chan: u8,
    /// `num` field.
    pub num: i8,
    /// `aux` text, where present.
    pub aux: Option<String>,
}

impl Annotation {
    /// The annotation's mnemonic (`N`, `V`, `(`, `p`, …).
    pub fn symbol(&self) -> &'static str {
        symbol(self.code)
    }
}

const SKIP: u16 = 59;
const NUM: u16 = 60;
const SUB: u16 = 61;
const CHN: u16 = 62;
const AUX: u16 = 63;

/// The mnemonic of annotation code `code` (the WFDB library's `ecgcodes.h`).
pub fn symbol(code: u8) -> &'static str {
    const TABLE: [&str; 50] = [
        " ", "N", "L", "R", "a", "V", "F", "J", "A", "S", "E", "j", "/", "Q", "~", "[15]", "|",
        "[17]", "s", "T", "*", "D", "\"", "=", "p", "B", "^", "t", "+", "u", "?", "!", "[", "]",
        "e", "n", "@", "x", "f", "(", ")", "r", "[42]", "[43]", "[44]", "[45]", "[46]", "[47]",
        "[48]", "[49]",
    ];
    TABLE.get(code as usize).copied().unwrap_or("?code")
}

/// Whether a symbol counts as a beat in beat-by-beat scoring (ANSI/AAMI EC57;
/// the list of `../shared/data/README.md`).
pub fn is_beat(symbol: &str) -> bool {
    matches!(
        symbol,
        "N" | "L"
            | "R"
            | "B"
            | "A"
            | "a"
            | "J"
            | "S"
            | "V"
            | "r"
            | "F"
            | "e"
            | "j"
            | "n"
            | "E"
            | "/"
            | "f"
            | "Q"
            | "?"
    )
}

/// Reads every annotation of `path`.
pub fn read_annotations(path: &Path) -> Result<Vec<Annotation>, WfdbError> {
    let bytes = std::fs::read(path).map_err(|e| WfdbError::new(path, e.to_string()))?;
    parse(&bytes).map_err(|m| WfdbError::new(path, m))
}

fn parse(bytes: &[u8]) -> Result<Vec<Annotation>, String> {
    let word = |i: usize| -> Option<u16> {
        bytes
            .get(i..i + 2)
            .map(|b| u16::from_le_bytes([b[0], b[1]]))
    };
    let mut out: Vec<Annotation> = Vec::new();
    let (mut sample, mut i) = (0u64, 0usize);
    // Fields set by NUM and CHN persist to later annotations (annot(5)).
    let (mut num, mut chan) = (0i8, 0u8);
    // Files may end without the 0-word terminator.
    while let Some(w) = word(i) {
        i += 2;
        let (code, interval) = (w >> 10, w & 0x3ff);
        match code {
            0 if interval == 0 => break,
            SKIP => {
                let hi = word(i).ok_or("truncated SKIP")?;
                let lo = word(i + 2).ok_or("truncated SKIP")?;
                i += 4;
                // PDP-11 long: high 16 bits first.
                let skip = ((u32::from(hi) << 16) | u32::from(lo)) as i32;
                sample = sample
                    .checked_add_signed(i64::from(skip))
                    .ok_or_else(|| format!("SKIP of {skip} samples before sample 0"))?;
            }
            NUM => {
                num = interval as i16 as i8;
                if let Some(a) = out.last_mut() {
                    a.num = num;
                }
            }
            SUB => {
                if let Some(a) = out.last_mut() {
                    a.subtype = interval as i16 as i8;
                }
            }
            CHN => {
                chan = interval as u8;
                if let Some(a) = out.last_mut() {
                    a.chan = chan;
                }
            }
            AUX => {
                let n = interval as usize;
                let text = bytes.get(i..i + n).ok_or("truncated AUX string")?;
                i += n + (n & 1);
                if let Some(a) = out.last_mut() {
                    a.aux = Some(
                        String::from_utf8_lossy(text)
                            .trim_end_matches('\0')
                            .to_owned(),
                    );
                }
            }
            c => {
                sample += u64::from(interval);
                out.push(Annotation {
                    sample,
                    code: c as u8,
                    subtype: 0,
                    chan,
                    num,
                    aux: None,
                });
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(code: u16, interval: u16) -> [u8; 2] {
        ((code << 10) | interval).to_le_bytes()
    }

    #[test]
    fn codes_intervals_skip_and_aux() {
        let mut b = Vec::new();
        b.extend(w(1, 100)); // N at 100
        b.extend(w(AUX, 3));
        b.extend(b"(N\0\0");
        b.extend(w(SKIP, 0));
        b.extend(0u16.to_le_bytes()); // high word
        b.extend(2000u16.to_le_bytes()); // low word
        b.extend(w(5, 7)); // V at 100 + 2000 + 7
        b.extend(w(0, 0));
        let a = parse(&b).unwrap();
        assert_eq!(a.len(), 2);
        assert_eq!(
            (a[0].sample, a[0].symbol(), a[0].aux.as_deref()),
            (100, "N", Some("(N"))
        );
        assert_eq!((a[1].sample, a[1].symbol()), (2107, "V"));
    }

    #[test]
    fn beat_symbols() {
        assert!(is_beat("N") && is_beat("V") && is_beat("/"));
        assert!(!is_beat("+") && !is_beat("~") && !is_beat("p"));
    }
}
