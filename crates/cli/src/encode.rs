//! The text of outputs: CSV through the `csv` crate (the one CSV writer of the command line)
//! and pretty JSON, both refused (exit 1) when a number is not finite, naming the column and
//! row or the JSON field. [`crate::output`] re-exports these and writes the text.

use anyhow::anyhow;
use serde::Serialize;

use crate::failure::Failure;

/// Refuse a CSV text holding a non-finite number (exit 1), naming the file or stream
/// (`what`), the column and the data row (1 = the first after the header).
pub(crate) fn check_csv(what: &str, text: &str) -> Result<(), Failure> {
    let mut reader = csv::ReaderBuilder::new()
        .flexible(true)
        .from_reader(text.as_bytes());
    let header: Vec<String> = reader
        .headers()
        .map(|h| h.iter().map(str::to_owned).collect())
        .unwrap_or_default();
    for (row, record) in reader.records().enumerate() {
        let Ok(record) = record else { continue };
        for (col, field) in record.iter().enumerate() {
            if field.trim().parse::<f64>().is_ok_and(|v| !v.is_finite()) {
                let column = header
                    .get(col)
                    .map_or_else(|| format!("#{}", col + 1), Clone::clone);
                return Err(Failure::compute(anyhow!(
                    "{what}: column `{column}`, row {}: the value is not finite (not a number or infinite); nothing was written",
                    row + 1
                )));
            }
        }
    }
    Ok(())
}

/// Records (the header first) as CSV through the `csv` crate, the one CSV writer of the
/// command line (fields quoted where they hold a comma, a quote or a line break; lines end in
/// `\n`), refused if a number is not finite ([`check_csv`]).
pub(crate) fn csv_records<R, F>(what: &str, records: R) -> Result<String, Failure>
where
    R: IntoIterator,
    R::Item: IntoIterator<Item = F>,
    F: AsRef<[u8]>,
{
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in records {
        w.write_record(r).map_err(Failure::compute)?;
    }
    finish_csv(what, w)
}

fn finish_csv(what: &str, w: csv::Writer<Vec<u8>>) -> Result<String, Failure> {
    let bytes = w
        .into_inner()
        .map_err(|e| Failure::compute(anyhow!("{what}: {e}")))?;
    let text = String::from_utf8(bytes).map_err(Failure::compute)?;
    check_csv(what, &text)?;
    Ok(text)
}

/// Rows as CSV with a header row (the field names), through the `csv` crate (fields quoted
/// where needed), refused if a number is not finite ([`check_csv`]).
pub(crate) fn to_csv<T: Serialize>(what: &str, rows: &[T]) -> Result<String, Failure> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).map_err(Failure::compute)?;
    }
    finish_csv(what, w)
}

/// `value` as pretty JSON with a final newline, refused (exit 1) if it holds a non-finite
/// number, naming the file or stream (`what`) and the field's path
/// ([`crate::finite::check_finite`]).
pub(crate) fn to_json<T: Serialize>(what: &str, value: &T) -> Result<String, Failure> {
    crate::finite::check_finite(value).map_err(|path| {
        Failure::compute(anyhow!(
            "{what}: `{path}` is not finite (not a number or infinite); nothing was written"
        ))
    })?;
    let mut s = serde_json::to_string_pretty(value).map_err(Failure::compute)?;
    s.push('\n');
    Ok(s)
}
