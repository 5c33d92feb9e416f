//! `file:` URIs as importers pass them for the resource location.

use std::path::PathBuf;

/// The local path of a `file:` URI: `file:///p`, `file:/p`, `file://localhost/p`,
/// with percent escapes decoded. Other schemes and hosts give `None`.
pub fn file_uri_to_path(uri: &str) -> Option<PathBuf> {
    let rest = uri
        .strip_prefix("file:")
        .or_else(|| uri.strip_prefix("FILE:"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // Authority form: empty host or localhost.
        let slash = after.find('/')?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        &after[slash..]
    } else if rest.starts_with('/') {
        rest
    } else {
        return None;
    };
    let decoded = percent_decode(path)?;
    Some(PathBuf::from(decoded))
}

fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    // The URI forms of NOTES section 2 (RFC 8089 file URIs).
    #[test]
    fn accepted_forms() {
        let p = Some(PathBuf::from("/tmp/fmu/resources"));
        assert_eq!(file_uri_to_path("file:///tmp/fmu/resources"), p);
        assert_eq!(file_uri_to_path("file:/tmp/fmu/resources"), p);
        assert_eq!(file_uri_to_path("file://localhost/tmp/fmu/resources"), p);
        assert_eq!(
            file_uri_to_path("file:///tmp/my%20fmu/r%C3%A9s"),
            Some(PathBuf::from("/tmp/my fmu/rés"))
        );
    }

    #[test]
    fn rejected_forms() {
        assert_eq!(file_uri_to_path("http://x/y"), None);
        assert_eq!(file_uri_to_path("file://otherhost/y"), None);
        assert_eq!(file_uri_to_path("file:relative"), None);
        assert_eq!(file_uri_to_path("file:///bad%2"), None);
        assert_eq!(file_uri_to_path("file:///bad%zz"), None);
    }
}
