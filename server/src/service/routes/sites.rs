//! The built-in sites an operability job may name (`"site": NAME`): published, cited sea-state
//! tables compiled into the model crate, each with its cells as the model reads them.

use axum::routing::get;
use axum::{Json, Router};
use dpcap_shared::capability::site::builtin_sites::{
    BUILTIN_SITES, BuiltinSite, builtin_site, builtin_site_names,
};
use serde::Serialize;
use utoipa::ToSchema;

use crate::service::extract::Path;
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::state::Shared;

pub fn router() -> Router<Shared> {
    Router::new()
        .route("/api/v1/sites", get(list_sites))
        .route("/api/v1/sites/{name}", get(get_site))
}

/// One cell as the model reads it (full scale).
#[derive(Debug, Serialize, ToSchema)]
pub struct SiteCell {
    pub hs_m: f64,
    pub tp_s: f64,
    /// The table's probability (%, over the year).
    pub probability: f64,
    /// The 1-hour mean wind at 10 m, m/s (the table's 19.5 m wind brought down).
    pub wind_mps: Option<f64>,
}

/// A built-in site.
#[derive(Debug, Serialize, ToSchema)]
pub struct SiteDoc {
    pub name: String,
    pub title: String,
    /// The citation, named in every answer over the site.
    pub source: String,
    pub probability_total: f64,
    pub cells: Vec<SiteCell>,
}

fn doc(site: BuiltinSite) -> SiteDoc {
    SiteDoc {
        name: site.name.into(),
        title: site.title.into(),
        source: site.source.into(),
        probability_total: site.cells.iter().map(|c| c.probability).sum(),
        cells: site
            .cells
            .iter()
            .map(|c| SiteCell {
                hs_m: c.hs_m,
                tp_s: c.tp_s,
                probability: c.probability,
                wind_mps: c.wind_mps,
            })
            .collect(),
    }
}

#[utoipa::path(get, path = "/api/v1/sites", tag = "sites",
    responses((status = 200, description = "the built-in sites (scatter diagrams of published, cited tables) an operability job may name", body = Vec<SiteDoc>)))]
pub async fn list_sites() -> Json<Vec<SiteDoc>> {
    Json(
        BUILTIN_SITES
            .iter()
            .filter_map(|(name, _)| builtin_site(name))
            .map(doc)
            .collect(),
    )
}

#[utoipa::path(get, path = "/api/v1/sites/{name}", tag = "sites",
    params(("name" = String, Path, description = "a built-in site's name")),
    responses((status = 200, description = "the site, its citation and its cells", body = SiteDoc),
        (status = 404, response = ProblemResponse)))]
pub async fn get_site(Path(name): Path<String>) -> Result<Json<SiteDoc>, Problem> {
    builtin_site(&name).map(doc).map(Json).ok_or_else(|| {
        Problem::not_found(format!(
            "no built-in site '{name}' (there are: {})",
            builtin_site_names()
        ))
    })
}
