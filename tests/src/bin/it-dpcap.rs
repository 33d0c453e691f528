//! The dpcap binary, built inside this crate so its integration tests can start it as a real process.

#[global_allocator]
static ALLOCATOR: dpcap_cli::Allocator = dpcap_cli::Allocator;

fn main() -> std::process::ExitCode {
    dpcap_cli::main()
}
