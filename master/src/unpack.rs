//! Unpacking an archive (an FMU, an SSP): the whole archive into a temporary
//! directory, as the FMI implementers' guide recommends for FMUs ("When
//! possible, implementations should unpack the complete ZIP archive content
//! in one location since some FMUs depend on this", Packaging, Access to FMU
//! package content), with the model description kept in memory for the
//! parser (read once, not back from disk). Entries named with a leading `./`
//! or with `\` separators, which the guide asks importers to accept, land
//! where `/` would put them; an entry whose name leaves the archive's
//! directory, or that is a symbolic link, is refused by name; an archive
//! that holds more entries or unpacks to more bytes than [`LIMITS`] allows
//! (a zip bomb) is refused as soon as it passes the limit, counted in the
//! bytes actually decompressed, not the sizes the archive declares.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// The file at an FMU's root that describes the model.
const MODEL_DESCRIPTION: &str = "modelDescription.xml";

/// What an archive may hold; past these it is refused, so that unpacking
/// one uses bounded memory and disk.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Entries, files and directories.
    pub entries: usize,
    /// Bytes of every entry unpacked.
    pub total: u64,
    /// Bytes of the model description, which is read into memory.
    pub description: u64,
}

/// The limits of [`unpack`] and [`extract`]: 100,000 entries, 4 GiB
/// unpacked (the largest FMUs, with binaries for every platform and tables
/// in their resources, hold a few hundred MB) and a 128 MiB model
/// description (ours are at most 0.5 MB; tools' largest some tens of MB).
pub const LIMITS: Limits = Limits {
    entries: 100_000,
    total: 4 << 30,
    description: 128 << 20,
};

/// An FMU unpacked into a temporary directory (deleted when dropped).
#[derive(Debug)]
pub struct Unpacked {
    /// The directory holding the archive's entries.
    pub dir: tempfile::TempDir,
    /// The text of `modelDescription.xml`.
    pub model_description: String,
}

/// The path, relative to the unpacked directory, of the entry named `name`:
/// `/` or `\` separate, `.` and empty parts are skipped, `..` goes up; `None`
/// when the name is absolute, climbs out, or holds a NUL or a drive prefix.
fn relative_path(name: &str) -> Option<PathBuf> {
    if name.starts_with(['/', '\\']) || name.contains('\0') {
        return None;
    }
    let mut parts: Vec<&str> = Vec::new();
    for part in name.split(['/', '\\']) {
        match part {
            "" | "." => {}
            ".." => {
                parts.pop()?;
            }
            p if parts.is_empty() && p.ends_with(':') => return None,
            p => parts.push(p),
        }
    }
    Some(parts.iter().collect())
}

/// Unpacks the FMU at `path`. Errors name the entry and what is wrong with it.
pub fn unpack(path: &Path) -> Result<Unpacked, String> {
    unpack_with(path, 64 << 20, LIMITS)
}

/// [`unpack`], reading entries of up to `whole` bytes at once and streaming
/// larger ones, within `limits`.
fn unpack_with(path: &Path, whole: u64, limits: Limits) -> Result<Unpacked, String> {
    let (dir, kept) = extract_with(path, "fmi-rs", Some(MODEL_DESCRIPTION), whole, limits)?;
    let bytes =
        kept.ok_or_else(|| format!("the archive has no {MODEL_DESCRIPTION} at its root"))?;
    let model_description = String::from_utf8(bytes).map_err(|e| {
        format!(
            "{MODEL_DESCRIPTION} is not UTF-8 (byte {})",
            e.utf8_error().valid_up_to()
        )
    })?;
    Ok(Unpacked {
        dir,
        model_description,
    })
}

/// Unpacks the archive at `path` (an `.ssp`) into a temporary directory
/// named `prefix…`, within [`LIMITS`].
pub fn extract(path: &Path, prefix: &str) -> Result<tempfile::TempDir, String> {
    extract_with(path, prefix, None, 64 << 20, LIMITS).map(|(dir, _)| dir)
}

/// The error of `what` unpacking to more than `limit` bytes.
fn over(what: &str, limit: u64) -> String {
    format!(
        "{what} is larger than {} MiB, the most an archive may hold here (a zip bomb?)",
        limit >> 20
    )
}

/// The model description of the FMU at `path`, read from the archive
/// without unpacking it, within [`LIMITS`].
pub fn read_description(path: &Path) -> Result<String, String> {
    let file = std::fs::File::open(path).map_err(|e| format!("cannot open: {e}"))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("not a zip archive: {e}"))?;
    let entry = zip
        .by_name(MODEL_DESCRIPTION)
        .map_err(|e| format!("no {MODEL_DESCRIPTION} at the root: {e}"))?;
    let limit = LIMITS.description;
    if entry.size() > limit {
        return Err(over(MODEL_DESCRIPTION, limit));
    }
    let mut bytes = Vec::new();
    entry
        .take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("{MODEL_DESCRIPTION}: {e}"))?;
    if bytes.len() as u64 > limit {
        return Err(over(MODEL_DESCRIPTION, limit));
    }
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "{MODEL_DESCRIPTION} is not UTF-8 (byte {})",
            e.utf8_error().valid_up_to()
        )
    })
}

/// Unpacks every entry of the archive at `path` into a new temporary
/// directory named `prefix…`, keeping the bytes of the entry at `keep` (if
/// any); entries of up to `whole` bytes are read at once, larger ones
/// streamed.
fn extract_with(
    path: &Path,
    prefix: &str,
    keep: Option<&str>,
    whole: u64,
    limits: Limits,
) -> Result<(tempfile::TempDir, Option<Vec<u8>>), String> {
    let file = std::fs::File::open(path).map_err(|e| format!("cannot open: {e}"))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("not a zip archive: {e}"))?;
    if zip.len() > limits.entries {
        return Err(format!(
            "the archive has {} entries, more than the {} it may hold here (a zip bomb?)",
            zip.len(),
            limits.entries
        ));
    }
    let dir = tempfile::Builder::new()
        .prefix(prefix)
        .tempdir()
        .map_err(|e| format!("cannot create a directory to unpack into: {e}"))?;
    let mut kept = None;
    let mut chunk: Option<Vec<u8>> = None;
    // Bytes the entries still to come may unpack to.
    let mut left = limits.total;
    for i in 0..zip.len() {
        let entry = zip
            .by_index(i)
            .map_err(|e| format!("cannot read entry {i} of the archive: {e}"))?;
        let name = entry
            .name()
            .map_err(|e| format!("entry {i} has no readable name: {e}"))?
            .into_owned();
        let Some(rel) = relative_path(&name) else {
            return Err(format!(
                "entry \"{name}\" names a path outside the archive (absolute, or climbing out with ..)"
            ));
        };
        let out = dir.path().join(&rel);
        if entry.is_dir() || name.ends_with(['/', '\\']) {
            std::fs::create_dir_all(&out)
                .map_err(|e| format!("cannot create {}: {e}", out.display()))?;
            continue;
        }
        if entry.is_symlink() {
            return Err(format!(
                "entry \"{name}\" is a symbolic link; an archive here holds files and directories"
            ));
        }
        if let Some(parent) = out.parent() {
            std::fs::create_dir_all(parent)
                .map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
        }
        let keep = keep.is_some_and(|k| rel.as_os_str() == k);
        // What this entry may unpack to: what is left of the total, and for
        // the kept description its own limit.
        let (limit, what, shown) = if keep && limits.description < left {
            (limits.description, name.as_str(), limits.description)
        } else {
            (left, "the archive unpacked", limits.total)
        };
        let too_big = || over(what, shown);
        if entry.size() > limit {
            return Err(too_big());
        }
        #[cfg(unix)]
        let mode = entry.unix_mode();
        // Counted in the bytes decompressed: one past the limit is enough to
        // know, whatever the archive declares.
        let mut entry = entry.take(limit + 1);
        let decompress = |e: std::io::Error| format!("cannot decompress entry \"{name}\": {e}");
        let write = |e: std::io::Error| format!("cannot write {}: {e}", out.display());
        // An entry up to `whole` bytes is read at once (the fastest way, and
        // the description is kept); a larger one is streamed through a
        // buffer, so a resource never has to fit in memory.
        let size = entry.get_ref().size();
        let written = if keep || size <= whole {
            let mut bytes = Vec::with_capacity(usize::try_from(size.min(whole)).unwrap_or(0));
            entry.read_to_end(&mut bytes).map_err(decompress)?;
            if bytes.len() as u64 > limit {
                return Err(too_big());
            }
            std::fs::write(&out, &bytes).map_err(write)?;
            let n = bytes.len() as u64;
            if keep {
                kept = Some(bytes);
            }
            n
        } else {
            let chunk = chunk.get_or_insert_with(|| vec![0u8; 1 << 20]);
            let mut file = std::fs::File::create(&out).map_err(write)?;
            let mut n = 0u64;
            loop {
                let got = entry.read(chunk).map_err(decompress)?;
                if got == 0 {
                    break;
                }
                n += got as u64;
                if n > limit {
                    return Err(too_big());
                }
                file.write_all(&chunk[..got]).map_err(write)?;
            }
            n
        };
        left -= written;
        #[cfg(unix)]
        if let Some(mode) = mode {
            use std::os::unix::fs::PermissionsExt;
            // The owner keeps read and write: the directory must stay deletable.
            let mode = (mode & 0o777) | 0o600;
            std::fs::set_permissions(&out, std::fs::Permissions::from_mode(mode))
                .map_err(|e| format!("cannot set the mode of {}: {e}", out.display()))?;
        }
    }
    Ok((dir, kept))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;
    use std::path::Path;

    /// A temporary directory holding `m.fmu`, a zip of `entries`.
    fn fmu(entries: &[(&str, &[u8])]) -> (tempfile::TempDir, PathBuf) {
        let tmp = tempfile::tempdir().unwrap();
        let path = tmp.path().join("m.fmu");
        archive(&path, entries);
        (tmp, path)
    }

    /// Writes a zip holding `entries` (name, bytes; a name ending in `/` is a
    /// directory).
    fn archive(path: &Path, entries: &[(&str, &[u8])]) {
        let mut zip = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .unix_permissions(0o644);
        for (name, bytes) in entries {
            if let Some(d) = name.strip_suffix('/') {
                zip.add_directory(d, options).unwrap();
            } else {
                zip.start_file(*name, options).unwrap();
                zip.write_all(bytes).unwrap();
            }
        }
        zip.finish().unwrap();
    }

    #[test]
    fn unpacks_every_entry_and_keeps_the_description_in_memory() {
        let (_tmp, fmu) = fmu(&[
            ("modelDescription.xml", b"<fmiModelDescription/>"),
            ("binaries/", b""),
            ("binaries/linux64/m.so", b"\x7fELF"),
            ("resources/data/table.csv", b"1,2\n"),
            ("documentation/index.html", b"<html/>"),
        ]);
        let u = unpack(&fmu).unwrap();
        assert_eq!(u.model_description, "<fmiModelDescription/>");
        let root = u.dir.path();
        for (name, bytes) in [
            ("modelDescription.xml", &b"<fmiModelDescription/>"[..]),
            ("binaries/linux64/m.so", b"\x7fELF"),
            ("resources/data/table.csv", b"1,2\n"),
            ("documentation/index.html", b"<html/>"),
        ] {
            assert_eq!(std::fs::read(root.join(name)).unwrap(), bytes, "{name}");
        }
        let path = root.to_owned();
        drop(u);
        assert!(!path.exists(), "the directory goes with the import");
    }

    #[test]
    fn an_entry_larger_than_the_buffer_arrives_whole_and_a_bad_one_is_named() {
        // 2.5 MiB of seeded bytes, streamed (more than two passes of the 1 MiB
        // buffer) and read at once.
        let mut x = 0x9e37_79b9_7f4a_7c15_u64;
        let big: Vec<u8> = (0..5 << 19)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                (x >> 56) as u8
            })
            .collect();
        let (_tmp, fmu) = fmu(&[
            ("modelDescription.xml", b"<x/>"),
            ("resources/big.bin", &big),
        ]);
        for whole in [1 << 10, 64 << 20] {
            let u = unpack_with(&fmu, whole, LIMITS).unwrap();
            assert_eq!(u.model_description, "<x/>");
            assert!(std::fs::read(u.dir.path().join("resources/big.bin")).unwrap() == big);
        }
        // A stored entry whose bytes no longer match their CRC-32.
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
        let stored = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored);
        zip.start_file("modelDescription.xml", stored).unwrap();
        zip.write_all(b"<x/>").unwrap();
        zip.start_file("resources/a.txt", stored).unwrap();
        zip.write_all(b"UNIQUE-PAYLOAD").unwrap();
        zip.finish().unwrap();
        let mut bytes = std::fs::read(&fmu).unwrap();
        let at = bytes
            .windows(14)
            .position(|w| w == b"UNIQUE-PAYLOAD")
            .unwrap();
        bytes[at] ^= 1;
        std::fs::write(&fmu, bytes).unwrap();
        for whole in [0, 64 << 20] {
            let e = unpack_with(&fmu, whole, LIMITS).unwrap_err();
            assert!(
                e.starts_with("cannot decompress entry \"resources/a.txt\""),
                "{e}"
            );
        }
    }

    #[test]
    fn dot_prefixes_and_backslashes_land_where_slashes_would() {
        // The FMI implementers' guide (Packaging, Pathnames and Prefixes):
        // importers should accept a leading ./ and \ as the separator.
        let (_tmp, fmu) = fmu(&[
            ("./modelDescription.xml", b"<x/>"),
            ("resources\\sub\\a.txt", b"a"),
        ]);
        let u = unpack(&fmu).unwrap();
        assert_eq!(u.model_description, "<x/>");
        assert_eq!(
            std::fs::read(u.dir.path().join("resources/sub/a.txt")).unwrap(),
            b"a"
        );
        assert_eq!(relative_path("a/./b//c"), Some(PathBuf::from("a/b/c")));
        assert_eq!(relative_path("a/../b"), Some(PathBuf::from("b")));
    }

    #[test]
    fn a_path_out_of_the_archive_is_refused_by_name() {
        let (tmp, fmu) = fmu(&[
            ("modelDescription.xml", b"<x/>"),
            ("resources/../../escape.txt", b"!"),
        ]);
        let e = unpack(&fmu).unwrap_err();
        assert!(e.contains("\"resources/../../escape.txt\""), "{e}");
        assert!(e.contains("outside the archive"), "{e}");
        assert!(!tmp.path().parent().unwrap().join("escape.txt").exists());
        for bad in ["/etc/passwd", "\\x", "C:/x", "a/../../x", "a\0b"] {
            assert_eq!(relative_path(bad), None, "{bad}");
        }
    }

    #[test]
    fn no_model_description_and_no_zip_are_named() {
        let (_tmp, fmu) = fmu(&[("resources/a.txt", b"a")]);
        let e = unpack(&fmu).unwrap_err();
        assert_eq!(e, "the archive has no modelDescription.xml at its root");
        // A description in a subfolder is not the one at the root.
        archive(&fmu, &[("sub/modelDescription.xml", b"<x/>")]);
        assert!(
            unpack(&fmu)
                .unwrap_err()
                .contains("no modelDescription.xml")
        );
        archive(&fmu, &[("modelDescription.xml", b"<a>\xff</a>")]);
        assert_eq!(
            unpack(&fmu).unwrap_err(),
            "modelDescription.xml is not UTF-8 (byte 3)"
        );
        std::fs::write(&fmu, b"not a zip").unwrap();
        assert!(unpack(&fmu).unwrap_err().starts_with("not a zip archive"));
    }

    /// `limits` with the total, the entries or the description scaled down,
    /// so that a bomb that passes them is a few MiB to make.
    fn small(total: u64, entries: usize, description: u64) -> Limits {
        Limits {
            entries,
            total,
            description,
        }
    }

    #[test]
    fn a_zip_bomb_is_refused_once_it_passes_a_limit() {
        // Three entries of 600 KiB of zeros (deflated to about 600 bytes
        // each: the ratio of a bomb) against a 1 MiB total: refused at the
        // second, in the bytes decompressed, read at once or streamed.
        let zeros = vec![0u8; 600 << 10];
        let (tmp, fmu) = fmu(&[
            ("modelDescription.xml", b"<x/>"),
            ("resources/a.bin", &zeros),
            ("resources/b.bin", &zeros),
            ("resources/c.bin", &zeros),
        ]);
        assert!(std::fs::metadata(&fmu).unwrap().len() < 16 << 10);
        for whole in [1 << 10, 64 << 20] {
            let e = unpack_with(&fmu, whole, small(1 << 20, 10, 1 << 20)).unwrap_err();
            assert_eq!(
                e,
                "the archive unpacked is larger than 1 MiB, the most an archive may hold here (a zip bomb?)"
            );
        }
        // Within the limits it unpacks; the shipped limits hold it.
        assert!(unpack_with(&fmu, 1 << 10, small(2 << 20, 4, 1 << 20)).is_ok());
        assert!(unpack(&fmu).is_ok());
        // More entries than the limit, refused before any is unpacked.
        let e = unpack_with(&fmu, 1 << 10, small(2 << 20, 3, 1 << 20)).unwrap_err();
        assert_eq!(
            e,
            "the archive has 4 entries, more than the 3 it may hold here (a zip bomb?)"
        );
        drop(tmp);
    }

    #[test]
    fn a_description_past_its_limit_is_refused_before_it_is_read_whole() {
        // A 2 MiB description (spaces after the root) against a 1 MiB
        // limit, from the archive unpacked and read alone; the shipped limit
        // is 128 MiB, so that a 1 GB one is never read into memory.
        let mut md = b"<x/>".to_vec();
        md.resize(2 << 20, b' ');
        let (_tmp, fmu) = fmu(&[("modelDescription.xml", &md)]);
        let e = unpack_with(&fmu, 64 << 20, small(1 << 30, 10, 1 << 20)).unwrap_err();
        assert_eq!(
            e,
            "modelDescription.xml is larger than 1 MiB, the most an archive may hold here (a zip bomb?)"
        );
        assert_eq!(LIMITS.description, 128 << 20);
        assert_eq!(read_description(&fmu).unwrap().len(), 2 << 20);
    }

    #[test]
    fn a_symbolic_link_is_refused_by_name_in_an_fmu_and_an_ssp() {
        let tmp = tempfile::tempdir().unwrap();
        let path = tmp.path().join("m.fmu");
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
        let options = zip::write::SimpleFileOptions::default();
        zip.start_file("modelDescription.xml", options).unwrap();
        zip.write_all(b"<x/>").unwrap();
        zip.add_symlink("resources/passwd", "/etc/passwd", options)
            .unwrap();
        zip.finish().unwrap();
        let want = "entry \"resources/passwd\" is a symbolic link; an archive here holds files and directories";
        assert_eq!(unpack(&path).unwrap_err(), want);
        assert_eq!(extract(&path, "t").unwrap_err(), want);
    }
}
