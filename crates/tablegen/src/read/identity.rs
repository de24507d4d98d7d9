//! What `info` says about a table's identity: its `table_id` and whether the file of the
//! other format beside it (`X.csv` beside `X.h5`, and the other way round) holds the same
//! table.

use std::path::{Path, PathBuf};

use crate::io;

/// The file of the other format beside `path` (`.h5`/`.hdf5` <-> `.csv`), if it exists.
pub fn sibling(path: &Path) -> Option<PathBuf> {
    let ext = path.extension()?.to_str()?.to_ascii_lowercase();
    let candidates: &[&str] = match ext.as_str() {
        "h5" | "hdf5" => &["csv"],
        "csv" => &["h5", "hdf5"],
        _ => return None,
    };
    candidates
        .iter()
        .map(|e| path.with_extension(e))
        .find(|p| p.is_file())
}

/// The `info` lines (label, text) of the identity of `path`: its `table_id`, then what
/// the file beside it records. The file beside it is not verified, only its stored id
/// is read.
pub fn identity_lines(path: &Path) -> Vec<(&'static str, String)> {
    let id = io::stored_table_id(path).ok().flatten();
    let mut lines = vec![(
        "table_id",
        id.clone()
            .unwrap_or_else(|| "(not recorded: an older table or a hand-made file)".into()),
    )];
    let Some(other) = sibling(path) else {
        return lines;
    };
    let name = other.file_name().map_or_else(
        || other.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let text = match (id, io::stored_table_id(&other)) {
        (_, Err(e)) => format!("{name}: cannot read its table_id ({e})"),
        (_, Ok(None)) => format!("{name} records no table_id: cannot tell whether it holds the same table"),
        (None, Ok(Some(_))) => format!("{name} has a table_id and this file none: cannot tell whether they hold the same table"),
        (Some(a), Ok(Some(b))) if a == b => format!("{name} has the same table_id: the two files hold the same table"),
        (Some(_), Ok(Some(b))) => format!(
            "{name} has a DIFFERENT table_id {b}: the two files do not hold the same table \
             (one is older than the other, or was edited)"
        ),
    };
    lines.push(("beside it", text));
    lines
}
