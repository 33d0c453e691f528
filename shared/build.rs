//! Bakes the model fingerprint into the crate as `DPCAP_MODEL_FINGERPRINT` (see
//! `work::model_version` for why the model's identity is derived, not bumped by hand).

#[path = "build/fingerprint.rs"]
mod fingerprint;

use std::path::Path;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for dir in fingerprint::MODEL_DIRS {
        // a directory here makes cargo rerun this script when any file below it changes
        println!("cargo:rerun-if-changed={dir}");
    }
    println!("cargo:rerun-if-changed=build/fingerprint.rs");
    match fingerprint::fingerprint(root) {
        Ok(hex) => println!("cargo:rustc-env=DPCAP_MODEL_FINGERPRINT={hex}"),
        Err(e) => panic!("cannot read the model's files to fingerprint them: {e}"),
    }
}
