#[global_allocator]
static ALLOCATOR: dpcap_worker::Allocator = dpcap_worker::Allocator;

fn main() -> std::process::ExitCode {
    dpcap_server::server_main::main()
}
