//! JSON summaries (run metrics, manoeuvre metrics), pretty-printed and written
//! atomically.

use std::io::Write;
use std::path::Path;

use serde::Serialize;

use super::atomic_write;
use crate::error::OutputError;

/// Write `value` to `path` as pretty-printed JSON (two-space indent, trailing newline),
/// atomically: temporary file `<name>.tmp-<pid>` beside `path`, fsync, rename (see the
/// [module docs](super)). Non-finite floats are written as `null`, as serde_json does.
///
/// Errors: [`OutputError::Encode`] if `value` cannot be serialised (e.g. a map with
/// non-string keys), [`OutputError::Io`] if the file cannot be written; both name
/// `path`, and neither leaves a file behind.
pub fn write_json_atomic(path: &Path, value: &impl Serialize) -> Result<(), OutputError> {
    let mut bytes = serde_json::to_vec_pretty(value).map_err(|e| OutputError::Encode {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    bytes.push(b'\n');
    atomic_write(path, |file| {
        file.write_all(&bytes).map_err(|source| OutputError::Io {
            path: path.to_path_buf(),
            source,
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::roll_statistics;
    use std::collections::BTreeMap;

    #[test]
    fn json_summary_round_trip_and_no_leftovers() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("summary.json");
        let stats = roll_statistics(&[0.1, -0.2, 0.05]).unwrap();
        write_json_atomic(&path, &stats).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.ends_with("}\n"));
        assert!(text.contains("\n  \"max_abs_deg\": "), "{text}");
        let back: crate::stats::RollStats = serde_json::from_str(&text).unwrap();
        assert_eq!(back, stats);
        let entries: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(entries.len(), 1);
    }

    #[test]
    fn json_unserialisable_value_is_an_encode_error() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.json");
        let mut map = BTreeMap::new();
        map.insert(vec![1_u8], 2.0_f64); // non-string keys cannot be JSON object keys
        let err = write_json_atomic(&path, &map).unwrap_err();
        assert!(matches!(err, OutputError::Encode { .. }), "{err}");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }
}
