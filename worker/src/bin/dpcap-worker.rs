fn main() -> std::process::ExitCode {
    dpcap_worker::worker_main::main()
}
