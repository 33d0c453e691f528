//! The server binary, built inside this crate so its integration tests can start it as a real process.

#[global_allocator]
static ALLOCATOR: dpcap_worker::Allocator = dpcap_worker::Allocator;

fn main() -> std::process::ExitCode {
    dpcap_server::server_main::main()
}
