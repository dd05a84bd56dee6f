//! Reading a TOML file into a serde type with one-line errors that name the file, the
//! dotted key and the line.

use std::path::Path;

use serde::de::DeserializeOwned;

use crate::error::ConfigError;

/// 1-based line of a byte offset in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text.get(..offset)
        .map_or(0, |head| head.bytes().filter(|&b| b == b'\n').count())
        + 1
}

/// Read `path` and deserialize it.
///
/// # Errors
/// [`ConfigError::Io`] when the file cannot be read, [`ConfigError::Parse`] for a TOML
/// syntax error, an unknown key, a missing key or a wrong type.
pub fn read_toml<T: DeserializeOwned>(path: &Path) -> Result<T, ConfigError> {
    let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_toml(&text, path)
}

/// Deserialize TOML text; `path` names the file in errors.
///
/// # Errors
/// As [`read_toml`].
pub fn parse_toml<T: DeserializeOwned>(text: &str, path: &Path) -> Result<T, ConfigError> {
    let one_line = |message: &str| message.split_whitespace().collect::<Vec<_>>().join(" ");
    let deserializer = toml::Deserializer::parse(text).map_err(|e| ConfigError::Parse {
        path: path.to_path_buf(),
        message: format!(
            "line {}: {}",
            e.span().map_or(1, |s| line_of(text, s.start)),
            one_line(e.message())
        ),
    })?;
    serde_path_to_error::deserialize(deserializer).map_err(|e| {
        let key = match e.path().to_string() {
            root if root == "." => "(top level)".to_string(),
            path => path,
        };
        let inner = e.into_inner();
        let line = inner.span().map_or(1, |s| line_of(text, s.start));
        ConfigError::Parse {
            path: path.to_path_buf(),
            message: format!("line {line}, key `{key}`: {}", one_line(inner.message())),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Inner {
        a_m: f64,
    }

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Outer {
        inner: Inner,
    }

    #[test]
    fn unknown_key_names_file_line_and_key() {
        let e = parse_toml::<Outer>("[inner]\na_m = 1.0\nb_m = 2\n", Path::new("s.toml"))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("s.toml: line 3, key `inner"), "{e}");
        assert!(e.contains("unknown field `b_m`, expected `a_m`"), "{e}");
        assert!(!e.contains('\n'));
    }

    #[test]
    fn wrong_type_and_syntax() {
        let e = parse_toml::<Outer>("[inner]\na_m = \"x\"\n", Path::new("s.toml"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("key `inner.a_m`"), "{e}");
        let e = parse_toml::<Outer>("[inner\n", Path::new("s.toml"))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("s.toml: line 1"), "{e}");
        assert!(!e.contains('\n'));
    }
}
