//! Bakes the model fingerprint into the crate as `DPCAP_MODEL_FINGERPRINT` (see
//! `work::model_version` for why the model's identity is derived, not bumped by hand).

#[path = "build/fingerprint.rs"]
mod fingerprint;

use std::path::Path;

fn main() {
    // read at run time: cargo reuses a compiled build script for a checkout at another path
    // (a shared target directory), and the path baked in at compile time would fingerprint
    // that other checkout's files, or none once it is gone
    let manifest_dir = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let root = Path::new(&manifest_dir);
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
