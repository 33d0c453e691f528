//! The web dashboard: one small vanilla-JS app (hash routes) over the REST API, served by
//! `dpcap-server` itself at `/`. Everything it loads comes from this binary, so it works
//! offline: our HTML/JS/CSS (`server/dashboard/`, embedded at build time) and Plotly.js from the
//! `plotly` crate's embedded copy (nothing third-party is committed).

use std::sync::OnceLock;

use axum::Router;
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use dpcap_shared::simulation::builtin_scenarios::{builtin_scenario, builtin_scenario_names};
use serde_json::json;

const INDEX_HTML: &str = include_str!("../../../dashboard/index.html");
const APP_JS: &str = include_str!("../../../dashboard/app.js");
const PLOTS_JS: &str = include_str!("../../../dashboard/plots.js");
const STYLE_CSS: &str = include_str!("../../../dashboard/style.css");
const FAVICON_SVG: &str = include_str!("../../../dashboard/favicon.svg");

/// The dashboard's routes, to merge into the API router (whose token check and body limit then
/// apply to them too; they only read).
pub fn router<S: Clone + Send + Sync + 'static>() -> Router<S> {
    Router::new()
        .route("/", get(|| async { page(INDEX_HTML) }))
        .route("/assets/app.js", get(|| async { ours(JS, APP_JS) }))
        .route("/assets/plots.js", get(|| async { ours(JS, PLOTS_JS) }))
        .route("/assets/style.css", get(|| async { ours(CSS, STYLE_CSS) }))
        .route(
            "/assets/favicon.svg",
            get(|| async { ours("image/svg+xml", FAVICON_SVG) }),
        )
        .route("/assets/plotly.min.js", get(|| async { plotly() }))
        .route("/dashboard/scenarios", get(|| async { scenarios() }))
}

const JS: &str = "text/javascript; charset=utf-8";
const CSS: &str = "text/css; charset=utf-8";

fn page(html: &'static str) -> Response {
    ours("text/html; charset=utf-8", html)
}

/// Our own files: revalidated on every load, so a new server build shows at once.
fn ours(kind: &'static str, body: &'static str) -> Response {
    (
        [
            (header::CONTENT_TYPE, HeaderValue::from_static(kind)),
            (header::CACHE_CONTROL, HeaderValue::from_static("no-cache")),
        ],
        body,
    )
        .into_response()
}

/// Plotly.js (4.6 MB) changes only with the crate: a day in the browser's cache.
fn plotly() -> Response {
    (
        [
            (header::CONTENT_TYPE, HeaderValue::from_static(JS)),
            (
                header::CACHE_CONTROL,
                HeaderValue::from_static("public, max-age=86400"),
            ),
        ],
        plotly_js(),
    )
        .into_response()
}

/// The Plotly.js source the `plotly` crate embeds. The crate only hands it out wrapped in a
/// `<script>` tag (followed by MathJax's), so the first script's body is cut out, once.
pub fn plotly_js() -> &'static str {
    static JS: OnceLock<String> = OnceLock::new();
    JS.get_or_init(|| first_script(&plotly::Plot::offline_js_sources()).to_string())
}

fn first_script(html: &str) -> &str {
    html.split_once('>')
        .and_then(|(_, rest)| rest.split_once("</script>"))
        .map_or("", |(body, _)| body)
}

/// The built-in scenarios (the names of `dpcap scenarios`) with their documents: the API has no
/// endpoint for them, and the dashboard needs both the names (for the job form) and a scenario's
/// wind and setpoint (for the figures of a scenario job submitted by name).
fn scenarios() -> Response {
    axum::Json(scenario_list()).into_response()
}

fn scenario_list() -> Vec<serde_json::Value> {
    builtin_scenario_names()
        .into_iter()
        .filter_map(|name| builtin_scenario(&name))
        .map(|s| json!({"name": s.name, "description": s.description, "scenario": s}))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_plotly_is_the_whole_library_without_its_script_tag() {
        let js = plotly_js();
        assert!(
            js.trim_start().starts_with("/**\n* plotly.js v"),
            "{}",
            &js[..80]
        );
        assert!(!js.contains("</script>"));
        assert!(js.len() > 1_000_000, "{} bytes", js.len());
    }

    #[test]
    fn every_builtin_scenario_is_listed_with_its_document() {
        let list = scenario_list();
        let names: Vec<_> = list
            .iter()
            .map(|s| s["name"].as_str().unwrap_or(""))
            .collect();
        assert_eq!(names, builtin_scenario_names());
        for s in &list {
            assert_eq!(s["scenario"]["name"], s["name"]);
            assert!(s["scenario"]["mode"]["kind"].is_string(), "{s}");
        }
    }
}
