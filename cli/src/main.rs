#[global_allocator]
static ALLOCATOR: dpcap_cli::Allocator = dpcap_cli::Allocator;

fn main() -> std::process::ExitCode {
    dpcap_cli::main()
}
