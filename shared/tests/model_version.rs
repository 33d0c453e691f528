//! The model version is derived from the model's files, so a physics change cannot keep the
//! version (and with it, reruns reusing results stored by the old physics).

#[path = "../build/fingerprint.rs"]
mod fingerprint;

use dpcap_shared::work::items::{MODEL_FINGERPRINT, model_version};

#[test]
fn the_model_version_carries_the_fingerprint_of_the_model_files() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let now = fingerprint::fingerprint(root).expect("the model's files read");
    assert_eq!(MODEL_FINGERPRINT, now, "built from the files as they are");
    assert_eq!(
        model_version(),
        format!("dpcap-shared {} model {now}", env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn any_change_to_a_model_file_changes_the_fingerprint() {
    let copy = tempfile::tempdir().expect("a temporary directory");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for dir in fingerprint::MODEL_DIRS {
        for entry in walkdir::WalkDir::new(root.join(dir)) {
            let entry = entry.expect("a model file");
            let relative = entry.path().strip_prefix(root).expect("below the crate");
            let target = copy.path().join(relative);
            if entry.file_type().is_dir() {
                std::fs::create_dir_all(&target).expect("a directory");
            } else {
                std::fs::copy(entry.path(), &target).expect("a copy");
            }
        }
    }
    let before = fingerprint::fingerprint(copy.path()).expect("fingerprint");
    assert_eq!(before, MODEL_FINGERPRINT, "the copy hashes as the original");
    let table = copy.path().join("data/dnv-st0111-level1-environment.csv");
    let mut text = std::fs::read_to_string(&table).expect("the table");
    text.push('\n');
    std::fs::write(&table, text).expect("written");
    assert_ne!(
        fingerprint::fingerprint(copy.path()).expect("fingerprint"),
        before
    );
}
