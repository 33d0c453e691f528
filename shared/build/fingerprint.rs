//! The model fingerprint: SHA-256 over every file the model's results can depend on, shared by
//! `build.rs` (which bakes it into the crate) and the test that recomputes it.

use std::path::Path;

use sha2::{Digest, Sha256};

/// The directories of the model crate whose files make up the model: code, data tables, vessels.
pub const MODEL_DIRS: [&str; 3] = ["src", "data", "vessels"];

/// The first 16 hex digits of the SHA-256 over the files under `MODEL_DIRS` of `crate_root`, in
/// sorted path order, each as its relative path and its length-prefixed content (so no two file
/// sets hash the same bytes).
pub fn fingerprint(crate_root: &Path) -> std::io::Result<String> {
    let mut files = vec![];
    for dir in MODEL_DIRS {
        for entry in walkdir::WalkDir::new(crate_root.join(dir)) {
            let entry = entry?;
            if entry.file_type().is_file() {
                files.push(entry.into_path());
            }
        }
    }
    files.sort();
    let mut hash = Sha256::new();
    for path in files {
        let relative = path.strip_prefix(crate_root).unwrap_or(&path);
        let name = relative.to_string_lossy().replace('\\', "/");
        let content = std::fs::read(&path)?;
        hash.update(name.as_bytes());
        hash.update([0]);
        hash.update((content.len() as u64).to_le_bytes());
        hash.update(&content);
    }
    let mut hex = hex::encode(hash.finalize());
    hex.truncate(16);
    Ok(hex)
}
