fn main() -> std::process::ExitCode {
    dpcap_server::server_main::main()
}
