//! The OpenAPI 3.1 description of the API, served at `/api/openapi.json`: the handlers'
//! annotations (success bodies, the statuses particular to each operation) plus, added here in
//! one place, the error statuses every operation of a shape can answer and, on a server with a
//! token, the bearer scheme. The document follows the server's configuration: without a token
//! mutating calls need none and answer no 401, so it declares neither.

use axum::extract::State;
use axum::routing::get;
use axum::{Json, Router};
use utoipa::openapi::path::{Operation, ParameterIn};
use utoipa::openapi::security::{HttpAuthScheme, HttpBuilder, SecurityRequirement, SecurityScheme};
use utoipa::openapi::{Ref, RefOr};
use utoipa::{Modify, OpenApi};

use super::{
    events, hindcasts, jobs, level1, level2, reruns, results, site_limits, sites, utilisation,
    vessels, workers,
};
use crate::service::problem::{FieldProblem, ProblemBody, ProblemResponse};
use crate::service::state::Shared;

pub fn router() -> Router<Shared> {
    Router::new().route("/api/openapi.json", get(serve))
}

#[derive(OpenApi)]
#[openapi(
    info(
        title = "dpcap",
        description = "DP capability: static and dynamic polars, DNV-ST-0111 Level 1, Level 2-Site limiting winds and Level 3, operability over uploaded hindcasts and built-in sites, design studies, scenarios, reruns. Mutating calls need `Authorization: Bearer <token>` when the server has a token. Every error is an RFC 9457 problem (`application/problem+json`)."
    ),
    paths(
        workers::health,
        workers::list_workers,
        vessels::list_vessels,
        vessels::create_vessel,
        vessels::get_vessel,
        vessels::put_vessel,
        vessels::vessel_revisions,
        vessels::vessel_static_polar,
        vessels::vessel_parameters,
        level1::vessel_level1,
        level2::vessel_level2,
        utilisation::vessel_utilisation,
        site_limits::get_site_limits,
        site_limits::post_site_limits,
        sites::list_sites,
        sites::get_site,
        hindcasts::upload_hindcast,
        hindcasts::list_hindcasts,
        hindcasts::get_hindcast,
        reruns::rerun_vessel,
        jobs::submit_job,
        jobs::list_jobs,
        jobs::get_job,
        jobs::cancel_job,
        events::job_events,
        results::job_polar,
        results::job_level3,
        results::job_operability,
        results::job_study,
        results::job_cases,
        results::case_timeseries,
        results::job_timeseries,
        reruns::rerun_job,
        results::compare_jobs
    ),
    components(
        schemas(
            ProblemBody,
            FieldProblem,
            vessels::Format,
            vessels::TableFormat,
            results::CasesFormat,
            level1::Level1Format,
            dpcap_shared::thrust::Edition,
            crate::service::status::JobStatus,
            dpcap_shared::capability::site::hindcast::ConventionChoice,
            dpcap_shared::capability::site::weather::Axes
        ),
        responses(ProblemResponse)
    )
)]
pub struct ApiDoc;

/// The document of a server with a bearer token (`with_token`) or without one.
pub fn document(with_token: bool) -> utoipa::openapi::OpenApi {
    let mut doc = ApiDoc::openapi();
    CommonErrors { with_token }.modify(&mut doc);
    doc
}

async fn serve(State(s): State<Shared>) -> Json<utoipa::openapi::OpenApi> {
    Json(document(s.token.is_some()))
}

/// The error statuses that follow from an operation's shape, so each handler lists only its own:
/// 400 (a path parameter or the body does not parse), 401 (mutating calls without the token),
/// 413 (a body over the limit), 422 (a query parameter does not parse) and 500.
struct CommonErrors {
    with_token: bool,
}

const BEARER: &str = "bearer";

impl Modify for CommonErrors {
    fn modify(&self, openapi: &mut utoipa::openapi::OpenApi) {
        if self.with_token {
            let components = openapi.components.get_or_insert_with(Default::default);
            components.add_security_scheme(
                BEARER,
                SecurityScheme::Http(
                    HttpBuilder::new()
                        .scheme(HttpAuthScheme::Bearer)
                        .description(Some("the server's --token"))
                        .build(),
                ),
            );
        }
        for item in openapi.paths.paths.values_mut() {
            let operations = [
                (&mut item.get, false),
                (&mut item.post, true),
                (&mut item.put, true),
                (&mut item.delete, true),
            ];
            for (operation, mutating) in operations {
                if let Some(op) = operation.as_mut() {
                    add_common_errors(op, mutating && self.with_token);
                }
            }
        }
    }
}

fn has_parameter(op: &Operation, place: ParameterIn) -> bool {
    op.parameters.iter().flatten().any(|p| match p {
        RefOr::T(p) => p.parameter_in == place,
        RefOr::Ref(_) => false,
    })
}

/// The statuses of `op`'s shape; `guarded`: it needs the bearer token.
fn add_common_errors(op: &mut Operation, guarded: bool) {
    let with_body = op.request_body.is_some();
    let mut statuses = vec!["500"];
    if with_body || has_parameter(op, ParameterIn::Path) {
        statuses.push("400");
    }
    if has_parameter(op, ParameterIn::Query) || with_body {
        statuses.push("422");
    }
    if with_body {
        statuses.push("413");
    }
    if guarded {
        statuses.push("401");
        op.security = Some(vec![SecurityRequirement::new(BEARER, Vec::<String>::new())]);
    }
    for status in statuses {
        op.responses
            .responses
            .entry(status.to_string())
            .or_insert_with(|| RefOr::Ref(Ref::from_response_name("ProblemResponse")));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_operation_answers_its_errors_as_problems() {
        let doc = serde_json::to_value(document(true)).unwrap();
        let paths = doc["paths"].as_object().unwrap();
        assert!(paths.len() >= 15, "{}", paths.len());
        let get_job = &paths["/api/v1/jobs/{id}"]["get"]["responses"];
        for status in ["200", "400", "404", "500"] {
            assert!(
                get_job.get(status).is_some(),
                "GET /jobs/{{id}} lacks {status}"
            );
        }
        let submit = &paths["/api/v1/jobs"]["post"];
        for status in ["202", "400", "401", "413", "422", "500"] {
            assert!(
                submit["responses"].get(status).is_some(),
                "POST /jobs lacks {status}"
            );
        }
        assert_eq!(submit["security"][0]["bearer"], serde_json::json!([]));
        assert!(paths["/api/v1/jobs"]["get"].get("security").is_none());
        let problem = &doc["components"]["responses"]["ProblemResponse"]["content"];
        assert!(
            problem.get("application/problem+json").is_some(),
            "{problem}"
        );
    }

    /// Without a token the server guards nothing: its document declares no scheme, no
    /// security requirement and no 401, and is otherwise the same.
    #[test]
    fn a_server_without_a_token_documents_no_bearer_scheme() {
        let open = serde_json::to_value(document(false)).unwrap();
        let text = open.to_string();
        assert!(!text.contains("\"security\""), "no security requirement");
        assert!(open["components"].get("securitySchemes").is_none());
        let submit = &open["paths"]["/api/v1/jobs"]["post"]["responses"];
        assert!(submit.get("401").is_none() && submit.get("202").is_some());
        let guarded = serde_json::to_value(document(true)).unwrap();
        assert_eq!(
            open["paths"].as_object().unwrap().len(),
            guarded["paths"].as_object().unwrap().len()
        );
    }
}
