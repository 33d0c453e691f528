//! zenoh session settings shared by the server (router) and the workers (clients).

use std::path::PathBuf;

use anyhow::{Context, Result};
use zenoh::Config;

/// The router the workers connect to when told nothing else: the server on this host.
pub const DEFAULT_ROUTER: &str = "tcp/127.0.0.1:7447";

/// What the command lines say about zenoh.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct ZenohArgs {
    /// A zenoh configuration file (JSON5): TLS, authentication, scouting...; the flags below
    /// override its endpoints.
    #[arg(long, value_name = "FILE")]
    pub zenoh_config: Option<PathBuf>,
    /// Endpoint(s) to connect to, e.g. tcp/10.0.0.5:7447 (repeatable).
    #[arg(long, value_name = "ENDPOINT")]
    pub connect: Vec<String>,
    /// Endpoint(s) to listen on, e.g. tcp/0.0.0.0:7447 (repeatable).
    #[arg(long, value_name = "ENDPOINT")]
    pub zenoh_listen: Vec<String>,
}

fn base(args: &ZenohArgs, mode: &str) -> Result<Config> {
    let mut config = match &args.zenoh_config {
        Some(path) => Config::from_file(path)
            .map_err(|e| anyhow::anyhow!("{e}"))
            .with_context(|| format!("reading the zenoh configuration {}", path.display()))?,
        None => {
            // no file: nothing but the endpoints given, no multicast or gossip discovery (it
            // would make unrelated sessions on one network, or parallel tests, find each other)
            let mut c = Config::default();
            set(&mut c, "scouting/multicast/enabled", "false")?;
            set(&mut c, "scouting/gossip/enabled", "false")?;
            set(&mut c, "scouting/delay", "0")?;
            c
        }
    };
    set(&mut config, "mode", &json(mode))?;
    Ok(config)
}

fn set(config: &mut Config, key: &str, value: &str) -> Result<()> {
    config
        .insert_json5(key, value)
        .map_err(|e| anyhow::anyhow!("zenoh setting {key} = {value}: {e}"))
}

fn json<T: serde::Serialize>(value: T) -> String {
    serde_json::to_string(&value).unwrap_or_default()
}

/// The server's session: a zenoh router, listening where told (`tcp/127.0.0.1:7447` by default:
/// loopback only, until the operator opens it).
pub fn router_config(args: &ZenohArgs) -> Result<Config> {
    let mut config = base(args, "router")?;
    if !args.zenoh_listen.is_empty() {
        set(&mut config, "listen/endpoints", &json(&args.zenoh_listen))?;
    } else if args.zenoh_config.is_none() {
        set(&mut config, "listen/endpoints", &json([DEFAULT_ROUTER]))?;
    }
    if !args.connect.is_empty() {
        set(&mut config, "connect/endpoints", &json(&args.connect))?;
    }
    Ok(config)
}

/// A worker's session: a zenoh client of the router (the server's, or a zenohd), retrying until it
/// is reachable, so workers may start before the server and survive its restarts.
pub fn client_config(args: &ZenohArgs) -> Result<Config> {
    let mut config = base(args, "client")?;
    if !args.connect.is_empty() {
        set(&mut config, "connect/endpoints", &json(&args.connect))?;
    } else if args.zenoh_config.is_none() {
        set(&mut config, "connect/endpoints", &json([DEFAULT_ROUTER]))?;
    }
    set(&mut config, "connect/timeout_ms", "-1")?;
    set(&mut config, "connect/exit_on_failure", "false")?;
    if !args.zenoh_listen.is_empty() {
        set(&mut config, "listen/endpoints", &json(&args.zenoh_listen))?;
    }
    Ok(config)
}

/// Opens a session; zenoh needs a multi-thread tokio runtime.
pub async fn open(config: Config) -> Result<zenoh::Session> {
    zenoh::open(config)
        .await
        .map_err(|e| anyhow::anyhow!("opening the zenoh session: {e}"))
}
