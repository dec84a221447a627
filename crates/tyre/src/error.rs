//! The crate's error type.

/// Everything that can go wrong in `kandc-tyre`: a malformed or unsupported `.tir` file (with
/// the line number, 1-based, and the key), or an evaluation input that is not a number the
/// model can take.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A line inside a section is neither a comment, a `[SECTION]` header nor `KEY = VALUE`.
    #[error("line {line}: `{text}` is not `KEY = VALUE` (no `=`)")]
    MissingEquals {
        /// Line number, 1-based.
        line: usize,
        /// The line, without its comment.
        text: String,
    },

    /// `KEY =` with nothing after the `=` (a truncated file ends like this).
    #[error("line {line}: key {key} has no value after `=` (is the file truncated?)")]
    MissingValue {
        /// Line number, 1-based.
        line: usize,
        /// The key.
        key: String,
    },

    /// `= VALUE` with an empty key.
    #[error("line {line}: a value without a key")]
    MissingKey {
        /// Line number, 1-based.
        line: usize,
    },

    /// An unquoted value that is not a number.
    #[error("line {line}: key {key} = `{value}` is not a number")]
    NotANumber {
        /// Line number, 1-based.
        line: usize,
        /// The key.
        key: String,
        /// The value as written.
        value: String,
    },

    /// A quoted string without its closing quote (a truncated file ends like this).
    #[error(
        "line {line}: key {key} has a string without its closing quote (is the file truncated?)"
    )]
    UnterminatedString {
        /// Line number, 1-based.
        line: usize,
        /// The key.
        key: String,
    },

    /// A `[SECTION` header without its closing bracket.
    #[error("line {line}: section header `{text}` has no closing `]` (is the file truncated?)")]
    UnterminatedSection {
        /// Line number, 1-based.
        line: usize,
        /// The header as written.
        text: String,
    },

    /// A section this reader does not know (the known ones: [`crate::tir::KNOWN_SECTIONS`]).
    #[error("line {line}: unknown section [{name}]")]
    UnknownSection {
        /// Line number, 1-based.
        line: usize,
        /// The section name as written.
        name: String,
    },

    /// `KEY = VALUE` before the first `[SECTION]` header.
    #[error("line {line}: key {key} is outside any [SECTION]")]
    KeyOutsideSection {
        /// Line number, 1-based.
        line: usize,
        /// The key.
        key: String,
    },

    /// The same key twice.
    #[error("line {line}: key {key} is given again (first on line {first_line})")]
    DuplicateKey {
        /// Line number of the second occurrence, 1-based.
        line: usize,
        /// The key.
        key: String,
        /// Line number of the first occurrence.
        first_line: usize,
    },

    /// A row of a table section (e.g. `[SHAPE]`) that is not a list of numbers.
    #[error("line {line}: `{text}` in table section [{section}] is not a row of numbers")]
    BadTableRow {
        /// Line number, 1-based.
        line: usize,
        /// The section.
        section: String,
        /// The row as written.
        text: String,
    },

    /// A `[UNITS]` entry this reader cannot convert to SI.
    #[error("line {line}: unit {key} = '{unit}' is not supported (supported: {supported})")]
    UnknownUnit {
        /// Line number, 1-based.
        line: usize,
        /// The unit key (`LENGTH`, `FORCE`, `ANGLE`, `MASS`, `TIME`, `PRESSURE`).
        key: String,
        /// The unit as written.
        unit: String,
        /// The units accepted for this key.
        supported: &'static str,
    },

    /// A number where a string is expected or the other way round.
    #[error("line {line}: key {key} must be {expected}")]
    WrongType {
        /// Line number, 1-based.
        line: usize,
        /// The key.
        key: String,
        /// What the key takes.
        expected: &'static str,
    },

    /// `PROPERTY_FILE_FORMAT` or `FITTYP` names a model this crate does not evaluate.
    #[error("line {line}: {key} = {value} is not supported (supported: {supported})")]
    UnsupportedVersion {
        /// Line number, 1-based.
        line: usize,
        /// `PROPERTY_FILE_FORMAT` or `FITTYP`.
        key: &'static str,
        /// The value as written.
        value: String,
        /// The supported versions, in words.
        supported: &'static str,
    },

    /// Neither `PROPERTY_FILE_FORMAT` nor `FITTYP` is given.
    #[error(
        "the file names no model: [MODEL] has neither PROPERTY_FILE_FORMAT nor FITTYP (supported: {supported})"
    )]
    MissingVersion {
        /// The supported versions, in words.
        supported: &'static str,
    },

    /// A key the model cannot do without is absent.
    #[error("required key {key} is absent ({why})")]
    RequiredKeyAbsent {
        /// The key.
        key: &'static str,
        /// What it is needed for.
        why: &'static str,
    },

    /// A value outside what the model accepts.
    #[error("line {line}: key {key} = {value:.6e} is not allowed: {reason}")]
    InvalidValue {
        /// Line number, 1-based.
        line: usize,
        /// The key.
        key: &'static str,
        /// The value, in SI units.
        value: f64,
        /// What is allowed.
        reason: &'static str,
    },

    /// An evaluation input that is not a finite number.
    #[error("input {name} is not allowed: it must be a finite number")]
    NonFiniteInput {
        /// The input's field name (e.g. `slip_angle_rad`).
        name: &'static str,
    },

    /// An evaluation input outside its definition.
    #[error("input {name} = {value:.6e} is not allowed: {reason}")]
    InvalidInput {
        /// The input's field name (e.g. `slip_angle_rad`).
        name: &'static str,
        /// The value given.
        value: f64,
        /// What is allowed.
        reason: &'static str,
    },
}
