fn main() -> std::process::ExitCode {
    dpcap_server::cli::main()
}
