fn main() -> std::process::ExitCode {
    dpcap_cli::main()
}
