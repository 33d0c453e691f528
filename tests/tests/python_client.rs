//! The Python client (`clients/python/`, `dpcap_client`) against live servers, in the suite's
//! venv (tests/run.sh installs the package editable with its extras and the pinned generator):
//! - its generated layer, regenerated from the server's own `/api/openapi.json` with the pinned
//!   openapi-python-client, is byte for byte the committed one (the client cannot drift);
//! - the hand layer's tests (`clients/python/tests`, pytest) pass against a server with a token
//!   and embedded workers: every job kind submitted, waited for and read back as frames;
//! - the example notebook runs headless without a cell error;
//! - the README's five-line example runs (the same lines as docs/api.md's) against a server
//!   without a token.
//!
//! Where python3 lacks the package these fail, saying how to get it; they never skip.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use dpcap_tests::service::Server;

const SERVER: &str = env!("CARGO_BIN_EXE_it-server");
const CLIENT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../clients/python");
const TOKEN: &str = "python-client-token";

/// The venv's python3 with dpcap_client, pytest, nbclient and the generator.
fn python() -> &'static str {
    let probe = Command::new("python3")
        .args([
            "-c",
            "import dpcap_client, pytest, nbclient, ipykernel, matplotlib, openapi_python_client",
        ])
        .output();
    match probe {
        Ok(out) if out.status.success() => "python3",
        Ok(out) => panic!(
            "python3 lacks the Python client or its test tools ({}): run the suite with \
             `bash tests/run.sh`, whose venv has them, or `python3 -m pip install -e \
             'clients/python[pandas,notebook,test]' openapi-python-client==0.29.1`",
            String::from_utf8_lossy(&out.stderr).trim()
        ),
        Err(e) => panic!("python3 does not run ({e}): run the suite with `bash tests/run.sh`"),
    }
}

fn run(command: &mut Command) -> String {
    let out = command.output().expect("python3 runs");
    let text = format!(
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "{command:?} failed:\n{text}");
    text
}

/// Every file under `root` (its `__pycache__` aside) by relative path.
fn files(root: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut found = BTreeMap::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap().map(Result::unwrap) {
            let path = entry.path();
            if path.file_name().is_some_and(|n| n == "__pycache__") {
                continue;
            }
            if path.is_dir() {
                stack.push(path);
            } else {
                let relative = path.strip_prefix(root).unwrap().to_path_buf();
                found.insert(relative, std::fs::read(&path).unwrap());
            }
        }
    }
    found
}

#[test]
fn the_generated_layer_is_what_the_servers_document_generates() {
    let python = python();
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0", "--token", TOKEN],
    );
    let fresh = dir.path().join("generated");
    run(Command::new(python)
        .current_dir(CLIENT)
        .arg("regenerate.py")
        .arg(format!("{}/api/openapi.json", server.url))
        .arg("--output")
        .arg(&fresh));
    let (now, committed) = (
        files(&fresh),
        files(&Path::new(CLIENT).join("dpcap_client/generated")),
    );
    let differ: Vec<&PathBuf> = now
        .keys()
        .chain(committed.keys())
        .filter(|p| now.get(*p) != committed.get(*p))
        .collect();
    assert!(
        differ.is_empty(),
        "the committed client differs from the server's document in {differ:?}: run \
         `python clients/python/regenerate.py http://HOST/api/openapi.json` against a server \
         started with --token, and commit"
    );
    assert!(now.len() > 50, "{} files generated", now.len());
}

#[test]
fn the_hand_layer_and_the_notebook_run_against_a_live_server() {
    let python = python();
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "2", "--token", TOKEN],
    );
    let env = [("DPCAP_URL", server.url.as_str()), ("DPCAP_TOKEN", TOKEN)];
    let report = run(Command::new(python)
        .current_dir(CLIENT)
        .args(["-m", "pytest", "tests", "-q", "-p", "no:cacheprovider"])
        .envs(env));
    println!("{report}");
    assert!(
        report.contains(" passed") && !report.contains("skipped"),
        "{report}"
    );
    let ran = run(Command::new(python)
        .current_dir(CLIENT)
        .args(["run_notebook.py", "examples/design_comparison.ipynb"])
        .envs(env));
    assert!(ran.contains("code cells ran"), "{ran}");
}

/// The README's and docs/api.md's five lines, the same in both.
fn five_lines() -> String {
    let block = |file: &str| {
        let text = std::fs::read_to_string(Path::new(CLIENT).join("../..").join(file)).unwrap();
        let start = text
            .find("```python\nfrom dpcap_client import Client\n")
            .unwrap_or_else(|| panic!("{file} has the client's example"))
            + "```python\n".len();
        text[start..start + text[start..].find("```").unwrap()].to_string()
    };
    let (readme, api) = (block("README.md"), block("docs/api.md"));
    assert_eq!(
        readme, api,
        "README.md and docs/api.md show the same example"
    );
    assert_eq!(readme.lines().count(), 5, "{readme}");
    readme
}

#[test]
fn the_readmes_five_line_example_runs() {
    let python = python();
    let code = five_lines();
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "2"],
    );
    let printed = run(Command::new(python)
        .arg("-c")
        .arg(code.replace("http://127.0.0.1:8080", &server.url)));
    assert!(
        printed.contains("static_limit_kn") && printed.contains("DP capability-L1(8, 6, 5, 3)"),
        "{printed}"
    );
}
