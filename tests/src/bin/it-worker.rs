//! The worker binary, built inside this crate so its integration tests can start it as a real process.

#[global_allocator]
static ALLOCATOR: dpcap_worker::Allocator = dpcap_worker::Allocator;

fn main() -> std::process::ExitCode {
    dpcap_worker::worker_main::main()
}
