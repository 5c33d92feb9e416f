//! The `.fmu` archive, written reproducibly: entries in sorted order, fixed
//! timestamps (1980-01-01) and permissions, fixed deflate level.

use std::collections::BTreeMap;
use std::io::{Cursor, Write};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The archive's entries: path inside the archive → (bytes, executable).
pub type Entries = BTreeMap<String, (Vec<u8>, bool)>;

/// The archive bytes of `entries`.
pub fn zip_bytes(entries: &Entries) -> Result<Vec<u8>, String> {
    let mut w = ZipWriter::new(Cursor::new(Vec::new()));
    for (name, (bytes, executable)) in entries {
        if name.contains('\\') || name.starts_with('/') {
            return Err(format!(
                "archive entry '{name}' must be a relative path with forward slashes"
            ));
        }
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .compression_level(Some(9))
            .last_modified_time(DateTime::default())
            .unix_permissions(if *executable { 0o755 } else { 0o644 });
        w.start_file(name.as_str(), options)
            .map_err(|e| format!("{name}: {e}"))?;
        w.write_all(bytes).map_err(|e| format!("{name}: {e}"))?;
    }
    Ok(w.finish().map_err(|e| e.to_string())?.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_entries_same_bytes_and_readable() {
        let mut e = Entries::new();
        e.insert("b.txt".into(), (b"bbb".to_vec(), false));
        e.insert("a/x.so".into(), (vec![0u8; 1000], true));
        let one = zip_bytes(&e).unwrap();
        let two = zip_bytes(&e).unwrap();
        assert_eq!(one, two);
        let mut z = zip::ZipArchive::new(Cursor::new(one)).unwrap();
        assert_eq!(z.len(), 2);
        assert_eq!(z.by_index(0).unwrap().name().unwrap(), "a/x.so");
    }

    #[test]
    fn backslashes_are_refused() {
        let mut e = Entries::new();
        e.insert("binaries\\linux64\\x.so".into(), (vec![], true));
        assert!(zip_bytes(&e).unwrap_err().contains("forward slashes"));
    }
}
