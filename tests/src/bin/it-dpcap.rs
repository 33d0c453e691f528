//! The dpcap binary, built inside this crate so its integration tests can start it as a real process.

fn main() -> std::process::ExitCode {
    dpcap_cli::main()
}
