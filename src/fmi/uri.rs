//! fmuResourceLocation: a file URI, in the forms real importers send.

use std::path::PathBuf;

/// `file:///abs`, `file:/abs` and `file:////abs`, percent-encoded, to a local path.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let url = url::Url::parse(uri).map_err(|e| format!("{uri:?} is not a URI: {e}"))?;
    if url.scheme() != "file" {
        return Err(format!("{uri:?} is not a file: URI"));
    }
    if url
        .host_str()
        .is_some_and(|h| !h.is_empty() && h != "localhost")
    {
        return Err(format!("{uri:?} names a remote host"));
    }
    let path = url
        .to_file_path()
        .map_err(|_| format!("{uri:?} does not name a local path"))?;
    // `file:////abs` parses to the path `//abs`; it means `/abs`.
    let text = path.to_string_lossy();
    let trimmed = text.trim_start_matches('/');
    Ok(PathBuf::from(format!("/{trimmed}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn importer_forms_agree() {
        for uri in [
            "file:///tmp/a%20b/resources",
            "file:/tmp/a%20b/resources",
            "file:////tmp/a%20b/resources",
            "file://localhost/tmp/a%20b/resources",
        ] {
            assert_eq!(
                resource_path(uri).unwrap(),
                PathBuf::from("/tmp/a b/resources"),
                "{uri}"
            );
        }
        assert!(resource_path("http://example/x").is_err());
        assert!(resource_path("/tmp/plain").is_err());
    }
}
