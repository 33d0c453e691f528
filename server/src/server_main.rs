//! `dpcap-server`: the HTTP API over a SQLite file.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::Parser;

use crate::service::api::{AppState, router};
use crate::service::store::Store;

#[derive(Parser, Debug)]
#[command(name = "dpcap-server", version, about = "dpcap HTTP service")]
struct Args {
    /// Address to listen on (loopback by default; port 0 picks a free one).
    #[arg(long, default_value = "127.0.0.1:8080")]
    listen: SocketAddr,
    /// SQLite database file (created with the migrations applied when missing).
    #[arg(long, default_value = "./dpcap.sqlite")]
    database: PathBuf,
    /// Embedded workers running cases inside this process (default: one per core; 0 = none).
    #[arg(long)]
    workers: Option<usize>,
}

pub fn main() -> ExitCode {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| "info".into()),
        )
        .with_writer(std::io::stderr)
        .init();
    let args = Args::parse();
    let runtime = match tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
    {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: starting the runtime: {e}");
            return ExitCode::FAILURE;
        }
    };
    match runtime.block_on(serve(args)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

async fn serve(args: Args) -> Result<()> {
    let store = Store::open(&args.database)
        .await
        .with_context(|| format!("opening the database {}", args.database.display()))?;
    let listener = tokio::net::TcpListener::bind(args.listen)
        .await
        .with_context(|| format!("listening on {}", args.listen))?;
    let address = listener.local_addr()?;
    // the first line on stdout tells scripts and tests where the service is
    println!("listening on http://{address}");
    tracing::info!(
        "dpcap-server on http://{address}, database {}",
        args.database.display()
    );
    let workers = args
        .workers
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let released = store
        .release_leases_of_other_processes(&crate::service::workers::owner_prefix())
        .await?;
    if released > 0 {
        tracing::info!("resuming {released} cases leased before a restart");
    }
    crate::service::workers::spawn(&store, workers);
    tracing::info!("{workers} embedded workers");
    let (stop, shutdown) = tokio::sync::watch::channel(false);
    let app = router(AppState {
        store: store.clone(),
        shutdown,
    });
    axum::serve(listener, app)
        .with_graceful_shutdown(async move {
            shutdown_signal().await;
            // end the open event streams, or the graceful shutdown would wait for them
            let _ = stop.send(true);
        })
        .await?;
    store.close().await;
    tracing::info!("stopped");
    Ok(())
}

async fn shutdown_signal() {
    let interrupt = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        () = interrupt => {},
        () = terminate => {},
    }
}
