//! CSV tables: one header line, one row per point in row-major order, the columns of
//! [`Table::csv_columns`], then `status`, then `table_id` (the table's content identity,
//! [`super::identity`], the same text on every row).
//!
//! Numbers are printed with Rust's `{}` formatting of `f64`, the shortest text that reads
//! back to the same bits (`NaN` and `inf`/`-inf` for non-finite values, which
//! `pandas.read_csv` and Python's `float` both understand). Lines end with `\n`; fields
//! are quoted only when they need it (a status message with a comma). The output depends
//! only on the table, byte for byte.

use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::path::Path;

use super::identity::{flat_table_id, mismatch, table_id, TABLE_ID};
use super::{check_table, ColumnSource, IoError, STATUS};
use crate::table::{FlatTable, Table};

/// Write `table` as CSV to `path` (created or truncated). Use
/// [`write_atomically`](super::write_atomically) to protect an existing file.
pub fn write_csv(table: &Table, path: &Path) -> Result<(), IoError> {
    check_table(table, path)?;
    let id = table_id(table);
    let sources = table
        .csv_columns
        .iter()
        .map(|name| {
            ColumnSource::resolve(table, name).ok_or_else(|| IoError::InvalidTable {
                path: path.to_path_buf(),
                reason: format!("CSV column {name:?} is neither an axis nor a quantity"),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;

    let file = std::fs::File::create(path).map_err(|e| IoError::Create {
        path: path.to_path_buf(),
        detail: e.to_string(),
    })?;
    let write_err = |what: &str, e: ::csv::Error| IoError::Write {
        path: path.to_path_buf(),
        what: what.to_string(),
        detail: e.to_string(),
    };
    let mut wtr = ::csv::WriterBuilder::new()
        .terminator(::csv::Terminator::Any(b'\n'))
        .quote_style(::csv::QuoteStyle::Necessary)
        .from_writer(std::io::BufWriter::new(file));

    let header = table
        .csv_columns
        .iter()
        .map(String::as_str)
        .chain([STATUS, TABLE_ID]);
    wtr.write_record(header)
        .map_err(|e| write_err("the header line", e))?;

    let mut buf = String::new();
    for (row, status) in table.status.iter().enumerate() {
        for src in &sources {
            buf.clear();
            // Writing to a String cannot fail.
            // `{:?}` is the shortest round-trip form and keeps exponents (1e-300, 6.02e23).
            let _ = write!(buf, "{:?}", src.get(row));
            wtr.write_field(&buf)
                .map_err(|e| write_err(&format!("row {row}"), e))?;
        }
        wtr.write_field(status)
            .map_err(|e| write_err(&format!("row {row}"), e))?;
        wtr.write_field(&id)
            .map_err(|e| write_err(&format!("row {row}"), e))?;
        wtr.write_record(None::<&[u8]>)
            .map_err(|e| write_err(&format!("row {row}"), e))?;
    }
    let inner = wtr.into_inner().map_err(|e| IoError::Write {
        path: path.to_path_buf(),
        what: "the end of the file".to_string(),
        detail: e.error().to_string(),
    })?;
    inner.into_inner().map_err(|e| IoError::Write {
        path: path.to_path_buf(),
        what: "the end of the file".to_string(),
        detail: e.error().to_string(),
    })?;
    Ok(())
}

/// Open `path` as CSV with a header line.
fn open_reader(path: &Path) -> Result<::csv::Reader<std::io::BufReader<std::fs::File>>, IoError> {
    let file = std::fs::File::open(path).map_err(|e| IoError::Open {
        path: path.to_path_buf(),
        detail: e.to_string(),
    })?;
    Ok(::csv::ReaderBuilder::new()
        .has_headers(true)
        .from_reader(std::io::BufReader::new(file)))
}

/// Index of the identity column: the last column when it is named `table_id`.
fn id_column(header: &::csv::StringRecord) -> Option<usize> {
    let last = header.len().checked_sub(1)?;
    (header.get(last) == Some(TABLE_ID)).then_some(last)
}

/// The `table_id` of the CSV file `path` (from its first row; `None` without the column
/// or without rows).
pub(super) fn stored_table_id(path: &Path) -> Result<Option<String>, IoError> {
    let read_err = |what: &str, e: ::csv::Error| IoError::Read {
        path: path.to_path_buf(),
        what: what.to_string(),
        detail: e.to_string(),
    };
    let mut rdr = open_reader(path)?;
    let header = rdr
        .headers()
        .map_err(|e| read_err("the header line", e))?
        .clone();
    let Some(idx) = id_column(&header) else {
        return Ok(None);
    };
    let mut record = ::csv::StringRecord::new();
    if !rdr
        .read_record(&mut record)
        .map_err(|e| read_err("the first row", e))?
    {
        return Ok(None);
    }
    Ok(record.get(idx).map(str::to_string))
}

/// Read a CSV table written by [`write_csv`] (or any CSV with a header line, a `status`
/// column and numbers elsewhere). Columns keep the file order; the `status` column goes to
/// [`FlatTable::status`]. Numbers are parsed by Rust's `f64` parser, which accepts `NaN`,
/// `inf`, `-inf` and `infinity` in any case; an empty or non-numeric field is an error that
/// names the line and column.
///
/// A last column `table_id` is the table's identity, not a column of the result: it must
/// hold the same text on every row, and that text must be the [`flat_table_id`] of what
/// was read (else the file is refused as corrupt or edited). Without it the file is read
/// unchecked.
pub fn read_csv(path: &Path) -> Result<FlatTable, IoError> {
    let malformed = |reason: String| IoError::Malformed {
        path: path.to_path_buf(),
        reason,
    };
    let mut rdr = open_reader(path)?;
    let header = rdr
        .headers()
        .map_err(|e| IoError::Read {
            path: path.to_path_buf(),
            what: "the header line".to_string(),
            detail: e.to_string(),
        })?
        .clone();
    let layout = Layout::of(&header).map_err(malformed)?;
    let (flat, id) = read_rows(&mut rdr, &header, &layout, path)?;
    if let Some(id) = id {
        if flat_table_id(&flat) != id {
            return Err(malformed(mismatch(TABLE_ID)));
        }
    }
    Ok(flat)
}

/// Where the status and identity columns of a CSV header are.
struct Layout {
    status: usize,
    id: Option<usize>,
}

impl Layout {
    fn of(header: &::csv::StringRecord) -> Result<Layout, String> {
        if header.is_empty() {
            return Err("the file has no header line".to_string());
        }
        let mut seen = BTreeSet::new();
        for name in header.iter() {
            if !seen.insert(name) {
                return Err(format!("column {name:?} appears twice in the header"));
            }
        }
        let status = header
            .iter()
            .position(|h| h == STATUS)
            .ok_or_else(|| format!("the header has no {STATUS:?} column"))?;
        Ok(Layout {
            status,
            id: id_column(header),
        })
    }
}

/// The rows of a CSV file as flat columns, and the identity its rows hold.
fn read_rows(
    rdr: &mut ::csv::Reader<std::io::BufReader<std::fs::File>>,
    header: &::csv::StringRecord,
    layout: &Layout,
    path: &Path,
) -> Result<(FlatTable, Option<String>), IoError> {
    let malformed = |reason: String| IoError::Malformed {
        path: path.to_path_buf(),
        reason,
    };
    let is_number = |i: usize| i != layout.status && Some(i) != layout.id;
    let mut columns: Vec<(String, Vec<f64>)> = header
        .iter()
        .enumerate()
        .filter(|&(i, _)| is_number(i))
        .map(|(_, h)| (h.to_string(), Vec::new()))
        .collect();
    let mut status = Vec::new();
    let mut id: Option<String> = None;
    let mut record = ::csv::StringRecord::new();
    loop {
        let more = rdr.read_record(&mut record).map_err(|e| IoError::Read {
            path: path.to_path_buf(),
            what: format!("the row after data row {}", status.len()),
            detail: e.to_string(),
        })?;
        if !more {
            break;
        }
        let line = record.position().map_or(0, |p| p.line());
        let mut col = 0;
        for (i, field) in record.iter().enumerate() {
            if i == layout.status {
                status.push(field.to_string());
                continue;
            }
            if Some(i) == layout.id {
                match &id {
                    None => id = Some(field.to_string()),
                    Some(first) if first != field => {
                        return Err(malformed(format!(
                            "line {line}: the {TABLE_ID} {field:?} differs from the first row's {first:?}"
                        )))
                    }
                    Some(_) => {}
                }
                continue;
            }
            let value = field.parse::<f64>().map_err(|_| {
                malformed(format!(
                    "line {line}, column {:?}: cannot read {field:?} as a number",
                    header.get(i).unwrap_or("?")
                ))
            })?;
            if let Some((_, values)) = columns.get_mut(col) {
                values.push(value);
            }
            col += 1;
        }
    }
    Ok((FlatTable { columns, status }, id))
}
