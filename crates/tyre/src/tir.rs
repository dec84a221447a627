//! The TNO/MF-Tyre property-file text format (`.tir`), read into entries and tables with
//! their line numbers; what the entries mean is [`crate::parse_tir`]'s business.
//!
//! The format, as MF-Tyre, Adams/Tire, `CarSim` and Chrono write it:
//!
//! - `[SECTION]` headers (one of [`KNOWN_SECTIONS`]; any other is an error);
//! - `KEY = VALUE` lines, the value a number (`1.5`, `-2e-3`, Fortran's `1.0D+03`) or a
//!   string in single quotes (`'meter'`);
//! - comments: everything from a `$` or a `!` outside a quoted string to the end of the line
//!   (so a whole line starting with either is a comment);
//! - table sections ([`TABLE_SECTIONS`], e.g. `[SHAPE]`): an optional `{column names}` line,
//!   then rows of whitespace-separated numbers.
//!
//! Keys and section names are matched without regard to case and kept upper-case. Line ends
//! may be `\n` or `\r\n`.

use std::borrow::Cow;

use crate::error::Error;

/// The sections of the TNO property-file format this reader accepts.
pub const KNOWN_SECTIONS: [&str; 26] = [
    "MDI_HEADER",
    "UNITS",
    "MODEL",
    "DIMENSION",
    "OPERATING_CONDITIONS",
    "TIRE_CONDITIONS",
    "INERTIA",
    "VERTICAL",
    "STRUCTURAL",
    "CONTACT_PATCH",
    "INFLATION_PRESSURE_RANGE",
    "VERTICAL_FORCE_RANGE",
    "LONG_SLIP_RANGE",
    "SLIP_ANGLE_RANGE",
    "INCLINATION_ANGLE_RANGE",
    "SCALING_COEFFICIENTS",
    "LONGITUDINAL_COEFFICIENTS",
    "OVERTURNING_COEFFICIENTS",
    "LATERAL_COEFFICIENTS",
    "ROLLING_COEFFICIENTS",
    "ALIGNING_COEFFICIENTS",
    "TURNSLIP_COEFFICIENTS",
    "SHAPE",
    "LOADED_RADIUS_COEFFICIENTS",
    "BOTTOMING_CURVE",
    "DEFLECTION_LOAD_CURVE",
];

/// The known sections that hold a table of numbers instead of `KEY = VALUE` lines.
pub const TABLE_SECTIONS: [&str; 3] = ["SHAPE", "BOTTOMING_CURVE", "DEFLECTION_LOAD_CURVE"];

/// The value of a `KEY = VALUE` line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Value<'a> {
    /// An unquoted number, as written (no unit conversion).
    Number(f64),
    /// The text between the single quotes.
    Text(&'a str),
}

/// One `KEY = VALUE` line.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Entry<'a> {
    /// The section it is in, upper-case (one of [`KNOWN_SECTIONS`]).
    pub(crate) section: &'static str,
    /// The key, upper-case.
    pub(crate) key: Cow<'a, str>,
    /// The value.
    pub(crate) value: Value<'a>,
    /// The value as written (without the comment).
    pub(crate) raw: &'a str,
    /// Line number, 1-based.
    pub(crate) line: usize,
}

/// A table section, e.g. `[SHAPE]`, kept whole.
#[derive(Debug, Clone, PartialEq)]
pub struct TirTable {
    /// The section name, upper-case.
    pub section: &'static str,
    /// Line number of the `[SECTION]` header, 1-based.
    pub line: usize,
    /// The `{column names}` line's contents, if there is one.
    pub columns: Option<String>,
    /// The rows of numbers, as written (no unit conversion).
    pub rows: Vec<Vec<f64>>,
}

/// A whole file: its entries in file order and its tables.
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Lexed<'a> {
    pub(crate) entries: Vec<Entry<'a>>,
    pub(crate) tables: Vec<TirTable>,
}

/// Split off the comment: the code part of `line`, and whether a quote is left open.
fn strip_comment(line: &str) -> (&str, bool) {
    let mut quoted = false;
    // The delimiters are ASCII, so a byte index found here is a char boundary.
    for (i, b) in line.bytes().enumerate() {
        match b {
            b'\'' => quoted = !quoted,
            b'$' | b'!' if !quoted => return (&line[..i], false),
            _ => {}
        }
    }
    (line, quoted)
}

/// A number as `.tir` files write it: Rust's float syntax, or a Fortran `D` exponent.
/// Only finite numbers count (Rust would also read `inf` and `NaN`).
fn number(s: &str) -> Option<f64> {
    s.parse::<f64>()
        .ok()
        .or_else(|| {
            s.contains(['d', 'D'])
                .then(|| s.replace(['d', 'D'], "e").parse::<f64>().ok())
                .flatten()
        })
        .filter(|v| v.is_finite())
}

/// `s.trim()` (Unicode white space off both ends), without decoding characters when both
/// ends are ASCII after the ASCII white space is off: the bytes `trim_ascii` removes are
/// white space to `trim` too, and the only other ASCII white space is the vertical tab.
fn trim(s: &str) -> &str {
    let t = s.trim_ascii();
    match (t.as_bytes().first(), t.as_bytes().last()) {
        (Some(&a), Some(&b)) if a.is_ascii() && b.is_ascii() && a != 0x0b && b != 0x0b => t,
        (None, _) => t,
        _ => t.trim(),
    }
}

fn upper(s: &str) -> Cow<'_, str> {
    if s.bytes().any(|b| b.is_ascii_lowercase()) {
        Cow::Owned(s.to_ascii_uppercase())
    } else {
        Cow::Borrowed(s)
    }
}

/// Read the text of a `.tir` file into entries and tables (see the module docs for the format).
pub(crate) fn lex(text: &str) -> Result<Lexed<'_>, Error> {
    let mut out = Lexed::default();
    let mut section: Option<&'static str> = None;
    for (i, full) in text.lines().enumerate() {
        let line = i + 1;
        let (code, open_quote) = strip_comment(full);
        let code = trim(code);
        if code.is_empty() {
            continue;
        }
        if let Some(rest) = code.strip_prefix('[') {
            let Some(end) = rest.find(']') else {
                return Err(Error::UnterminatedSection {
                    line,
                    text: code.to_owned(),
                });
            };
            let name = trim(&rest[..end]);
            let Some(&known) = KNOWN_SECTIONS.iter().find(|k| k.eq_ignore_ascii_case(name)) else {
                return Err(Error::UnknownSection {
                    line,
                    name: name.to_owned(),
                });
            };
            section = Some(known);
            if TABLE_SECTIONS.contains(&known) {
                out.tables.push(TirTable {
                    section: known,
                    line,
                    columns: None,
                    rows: Vec::new(),
                });
            }
            continue;
        }
        if let Some(sec) = section
            && TABLE_SECTIONS.contains(&sec)
        {
            table_line(&mut out, sec, code, line)?;
            continue;
        }
        let Some((key, value)) = code.split_once('=') else {
            return Err(Error::MissingEquals {
                line,
                text: code.to_owned(),
            });
        };
        let key = trim(key);
        if key.is_empty() {
            return Err(Error::MissingKey { line });
        }
        let key = upper(key);
        let Some(section) = section else {
            return Err(Error::KeyOutsideSection {
                line,
                key: key.into_owned(),
            });
        };
        let raw = trim(value);
        let value = parse_value(raw, &key, line, open_quote)?;
        out.entries.push(Entry {
            section,
            key,
            value,
            raw,
            line,
        });
    }
    Ok(out)
}

fn parse_value<'a>(raw: &'a str, key: &str, line: usize, open: bool) -> Result<Value<'a>, Error> {
    if raw.is_empty() {
        return Err(Error::MissingValue {
            line,
            key: key.to_owned(),
        });
    }
    if let Some(rest) = raw.strip_prefix('\'') {
        return match rest.find('\'') {
            Some(end) if !open => Ok(Value::Text(trim(&rest[..end]))),
            _ => Err(Error::UnterminatedString {
                line,
                key: key.to_owned(),
            }),
        };
    }
    number(raw)
        .map(Value::Number)
        .ok_or_else(|| Error::NotANumber {
            line,
            key: key.to_owned(),
            value: raw.to_owned(),
        })
}

fn table_line(
    out: &mut Lexed<'_>,
    section: &'static str,
    code: &str,
    line: usize,
) -> Result<(), Error> {
    let table = out
        .tables
        .last_mut()
        .expect("a table section pushes its table at its header");
    if let Some(rest) = code.strip_prefix('{') {
        let columns = trim(rest.strip_suffix('}').unwrap_or(rest));
        table.columns = Some(columns.to_owned());
        return Ok(());
    }
    let row: Option<Vec<f64>> = code.split_whitespace().map(number).collect();
    match row {
        Some(row) => {
            table.rows.push(row);
            Ok(())
        }
        None => Err(Error::BadTableRow {
            line,
            section: section.to_owned(),
            text: code.to_owned(),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_quotes_and_fortran_exponents() {
        let l = lex("$ head\n[UNITS]\nLENGTH = 'meter' $ si\n[MODEL]\nfittyp = 6 ! mf 5.2\n[VERTICAL]\nFNOMIN = 4.85D+03\r\n")
            .unwrap();
        assert_eq!(l.entries.len(), 3);
        assert_eq!(l.entries[0].value, Value::Text("meter"));
        assert_eq!(l.entries[1].key, "FITTYP");
        assert_eq!(l.entries[1].value, Value::Number(6.0));
        assert_eq!(l.entries[2].value, Value::Number(4850.0));
        assert_eq!(l.entries[2].line, 7);
    }

    #[test]
    fn a_dollar_inside_quotes_is_text() {
        let l = lex("[MODEL]\nNAME = 'a$b!c' $ comment\n").unwrap();
        assert_eq!(l.entries[0].value, Value::Text("a$b!c"));
    }

    #[test]
    fn tables_are_kept() {
        let l =
            lex("[SHAPE]\n{radial width}\n 1.0 0.0\n 0.9 1.0\n[VERTICAL]\nFNOMIN = 1\n").unwrap();
        assert_eq!(l.tables.len(), 1);
        assert_eq!(l.tables[0].columns.as_deref(), Some("radial width"));
        assert_eq!(l.tables[0].rows, vec![vec![1.0, 0.0], vec![0.9, 1.0]]);
        assert_eq!(l.entries.len(), 1);
    }

    #[test]
    fn malformed_lines_name_line_and_key() {
        let cases: [(&str, Error); 7] = [
            (
                "[MODEL]\nFITTYP 6\n",
                Error::MissingEquals {
                    line: 2,
                    text: "FITTYP 6".into(),
                },
            ),
            (
                "[MODEL]\nFITTYP =\n",
                Error::MissingValue {
                    line: 2,
                    key: "FITTYP".into(),
                },
            ),
            (
                "[MODEL]\nFITTYP = six\n",
                Error::NotANumber {
                    line: 2,
                    key: "FITTYP".into(),
                    value: "six".into(),
                },
            ),
            (
                "[MODEL]\nTYRESIDE = 'LEF\n",
                Error::UnterminatedString {
                    line: 2,
                    key: "TYRESIDE".into(),
                },
            ),
            (
                "[MODEL\n",
                Error::UnterminatedSection {
                    line: 1,
                    text: "[MODEL".into(),
                },
            ),
            (
                "[TYRE_STUFF]\n",
                Error::UnknownSection {
                    line: 1,
                    name: "TYRE_STUFF".into(),
                },
            ),
            (
                "FITTYP = 6\n",
                Error::KeyOutsideSection {
                    line: 1,
                    key: "FITTYP".into(),
                },
            ),
        ];
        for (text, want) in cases {
            assert_eq!(lex(text).unwrap_err(), want, "{text:?}");
        }
        assert_eq!(
            lex("[SHAPE]\n1.0 x\n").unwrap_err(),
            Error::BadTableRow {
                line: 2,
                section: "SHAPE".into(),
                text: "1.0 x".into()
            }
        );
    }
}
