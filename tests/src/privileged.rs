//! Tests that need privileges this machine may lack (root: network namespaces, mounting a
//! tmpfs). Where the capability cannot be had they skip, saying why, unless
//! `DPCAP_PRIVILEGED_TESTS=required` says this machine can run them (`.ci/run` sets it: CI runs
//! as root): then a skip is a failure, so a suite told the machine is capable never passes
//! without them.

/// The environment variable, and the one value it takes.
pub const VARIABLE: &str = "DPCAP_PRIVILEGED_TESTS";
pub const REQUIRED: &str = "required";

/// Whether privileged tests must run here (`DPCAP_PRIVILEGED_TESTS=required`). Any other
/// non-empty value is a mistake and fails, rather than letting the tests skip.
pub fn required() -> bool {
    match std::env::var(VARIABLE) {
        Ok(v) if v == REQUIRED => true,
        Ok(v) if v.is_empty() => false,
        Ok(v) => panic!("{VARIABLE}={v}: the only value it takes is '{REQUIRED}'"),
        Err(_) => false,
    }
}

/// What a test does where it cannot get its capability (`reason`: what it could not do, and the
/// error): panics when privileged tests are required here, else prints `SKIPPED: reason` and
/// returns, so the test returns at once after it.
pub fn skip(reason: &str) {
    assert!(
        !required(),
        "{VARIABLE}={REQUIRED}, but this test cannot run here: {reason}"
    );
    println!("SKIPPED: {reason} (set {VARIABLE}={REQUIRED} to make this a failure)");
}

/// Runs a command of a capability probe; Err with the command and its error output when it
/// cannot be run or fails.
pub fn probe(program: &str, args: &[&str]) -> Result<(), String> {
    let command = format!("{program} {}", args.join(" "));
    match std::process::Command::new(program).args(args).output() {
        Ok(out) if out.status.success() => Ok(()),
        Ok(out) => Err(format!(
            "`{command}` failed ({}): {}",
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        )),
        Err(e) => Err(format!("`{command}` cannot be run: {e}")),
    }
}
