//! RFC 9457 problem details: every error the API returns is `application/problem+json`, the ones
//! the handlers raise (`Problem`) and the ones axum or a layer answers on its own (an unknown
//! method, a rejected extractor: `problem_responses` rewrites them). A 500 answers a generic
//! detail with the request's id; its cause goes to the log under that id.

use axum::Json;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use dpcap_shared::base::validation::ValidationErrors;
use serde::{Deserialize, Serialize};
use utoipa::{ToResponse, ToSchema};

pub const PROBLEM_JSON: &str = "application/problem+json";

/// One invalid field, by its path in the request (`thrusters[1].diameter`, `speeds_kn.step`).
#[derive(Debug, Clone, Serialize, Deserialize, ToSchema)]
pub struct FieldProblem {
    pub field: String,
    pub reason: String,
}

/// An RFC 9457 problem document.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct ProblemBody {
    /// Always `about:blank`: the status and title say what happened.
    #[serde(rename = "type")]
    pub kind: String,
    pub title: String,
    pub status: u16,
    pub detail: String,
    /// The invalid fields with their reasons (only on input errors).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub errors: Vec<FieldProblem>,
}

/// The reusable error response of the OpenAPI document.
#[derive(ToResponse)]
#[response(
    description = "an RFC 9457 problem: status, title, detail and, on input errors, the invalid fields by path",
    content_type = "application/problem+json"
)]
pub struct ProblemResponse(#[allow(dead_code)] ProblemBody);

/// An API error: status, title, detail, and the invalid fields when there are any.
#[derive(Debug)]
pub struct Problem {
    pub status: StatusCode,
    pub title: &'static str,
    pub detail: String,
    pub errors: Vec<FieldProblem>,
}

/// The cause of a 500, carried in the response's extensions to `problem_responses`, which logs
/// it with the request id (the client sees only that id).
#[derive(Clone, Debug)]
struct InternalCause(String);

impl Problem {
    pub fn new(status: StatusCode, title: &'static str, detail: impl Into<String>) -> Problem {
        Problem {
            status,
            title,
            detail: detail.into(),
            errors: vec![],
        }
    }

    pub fn not_found(detail: impl Into<String>) -> Problem {
        Problem::new(StatusCode::NOT_FOUND, "not found", detail)
    }

    pub fn bad_request(detail: impl Into<String>) -> Problem {
        Problem::new(StatusCode::BAD_REQUEST, "bad request", detail)
    }

    /// 422 with one entry per invalid field.
    pub fn invalid(errors: &ValidationErrors) -> Problem {
        Problem {
            status: StatusCode::UNPROCESSABLE_ENTITY,
            title: "invalid input",
            detail: errors.to_string(),
            errors: errors
                .0
                .iter()
                .map(|e| FieldProblem {
                    field: e.field.clone(),
                    reason: e.reason.clone(),
                })
                .collect(),
        }
    }

    /// 422 for one invalid field.
    pub fn field(field: &str, reason: impl Into<String>) -> Problem {
        Problem::field_with_status(StatusCode::UNPROCESSABLE_ENTITY, field, reason)
    }

    /// One invalid field with another status (400 for an unparsable path or query parameter).
    pub fn field_with_status(
        status: StatusCode,
        field: &str,
        reason: impl Into<String>,
    ) -> Problem {
        let reason = reason.into();
        Problem {
            status,
            title: if status == StatusCode::BAD_REQUEST {
                "bad request"
            } else {
                "invalid input"
            },
            detail: format!("{field}: {reason}"),
            errors: vec![FieldProblem {
                field: field.to_string(),
                reason,
            }],
        }
    }

    /// 422 from a `field: reason` message (the form of every validation message here); a
    /// message without a field path is reported against `fallback`.
    pub fn from_field_message(message: &str, fallback: &str) -> Problem {
        match message.split_once(": ") {
            Some((field, reason)) if !field.contains(' ') => Problem::field(field, reason),
            _ => Problem::field(fallback, message),
        }
    }

    /// 500: the cause is logged with the request id by `problem_responses`, never sent.
    pub fn internal(cause: impl std::fmt::Display) -> Problem {
        Problem {
            status: StatusCode::INTERNAL_SERVER_ERROR,
            title: "internal error",
            detail: cause.to_string(),
            errors: vec![],
        }
    }
}

impl From<sqlx::Error> for Problem {
    /// A database that cannot write (full disk, read-only file or directory, I/O error) is a
    /// 503 the client may retry: nothing committed is lost, the write was not made.
    fn from(e: sqlx::Error) -> Problem {
        let why = match sqlite_primary_code(&e) {
            Some(SQLITE_FULL) => Some("the database's disk is full"),
            Some(SQLITE_READONLY) => Some("the database is read-only"),
            Some(SQLITE_IOERR) => Some("the database cannot read or write its file"),
            _ => None,
        };
        match why {
            Some(why) => Problem::new(
                StatusCode::SERVICE_UNAVAILABLE,
                "storage unavailable",
                format!(
                    "{why} ({e}); what was committed before is kept, this request changed nothing: retry later"
                ),
            ),
            None => Problem::internal(format!("database: {e}")),
        }
    }
}

const SQLITE_READONLY: i64 = 8;
const SQLITE_IOERR: i64 = 10;
const SQLITE_FULL: i64 = 13;

/// SQLite's primary result code (the low byte of its extended code) of a database error.
fn sqlite_primary_code(e: &sqlx::Error) -> Option<i64> {
    let sqlx::Error::Database(db) = e else {
        return None;
    };
    db.code()?.parse::<i64>().ok().map(|c| c & 0xff)
}

fn problem_response(
    status: StatusCode,
    title: &str,
    detail: String,
    errors: Vec<FieldProblem>,
) -> Response {
    let body = ProblemBody {
        kind: "about:blank".to_string(),
        title: title.to_string(),
        status: status.as_u16(),
        detail,
        errors,
    };
    let mut response = (status, Json(body)).into_response();
    response
        .headers_mut()
        .insert(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON));
    response
}

impl IntoResponse for Problem {
    fn into_response(self) -> Response {
        if self.status == StatusCode::INTERNAL_SERVER_ERROR {
            let mut response = problem_response(
                self.status,
                self.title,
                "the server failed on this request".to_string(),
                vec![],
            );
            response.extensions_mut().insert(InternalCause(self.detail));
            return response;
        }
        let unavailable = self.status == StatusCode::SERVICE_UNAVAILABLE;
        let mut response = problem_response(self.status, self.title, self.detail, self.errors);
        if unavailable {
            response
                .headers_mut()
                .insert(header::RETRY_AFTER, HeaderValue::from_static("30"));
        }
        response
    }
}

/// The header carrying each request's id (set by the router's request-id layer).
pub const REQUEST_ID: &str = "x-request-id";

/// Middleware: an error response that is not problem+json already (axum's own 405, a layer's
/// rejection) becomes one, keeping its status, headers and text as the detail; a 500 logs its
/// cause with the request id and tells the client that id.
pub async fn problem_responses(
    request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let id = request
        .headers()
        .get(REQUEST_ID)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("-")
        .to_string();
    let response = next.run(request).await;
    let status = response.status();
    if let Some(InternalCause(cause)) = response.extensions().get::<InternalCause>() {
        tracing::error!(request_id = %id, "internal error: {cause}");
        return problem_response(
            status,
            "internal error",
            format!(
                "the server failed on this request; its log has the cause under request id {id}"
            ),
            vec![],
        );
    }
    let is_problem = response
        .headers()
        .get(header::CONTENT_TYPE)
        .is_some_and(|v| v.as_bytes().starts_with(PROBLEM_JSON.as_bytes()));
    if !(status.is_client_error() || status.is_server_error()) || is_problem {
        return response;
    }
    let (parts, body) = response.into_parts();
    let text = axum::body::to_bytes(body, 64 * 1024)
        .await
        .map(|b| String::from_utf8_lossy(&b).trim().to_string())
        .unwrap_or_default();
    let detail = if text.is_empty() {
        status.canonical_reason().unwrap_or("error").to_lowercase()
    } else {
        text
    };
    let title = status.canonical_reason().unwrap_or("error").to_lowercase();
    let mut rewritten = problem_response(status, &title, detail, vec![]);
    for (name, value) in &parts.headers {
        if name != header::CONTENT_TYPE && name != header::CONTENT_LENGTH {
            rewritten.headers_mut().append(name.clone(), value.clone());
        }
    }
    rewritten
}

#[cfg(test)]
mod tests {
    use sqlx::Connection;

    use super::*;

    /// SQLite's own errors for a database that cannot write, as the store meets them.
    #[test]
    fn a_database_that_cannot_write_is_a_503_and_other_errors_a_500() {
        crate::service::store::block_on(async {
            let mut db = sqlx::SqliteConnection::connect("sqlite::memory:")
                .await
                .unwrap();
            sqlx::query("CREATE TABLE t (x INTEGER)")
                .execute(&mut db)
                .await
                .unwrap();
            sqlx::query("PRAGMA query_only = ON")
                .execute(&mut db)
                .await
                .unwrap();
            let readonly = sqlx::query("INSERT INTO t VALUES (1)")
                .execute(&mut db)
                .await
                .unwrap_err();
            let p = Problem::from(readonly);
            assert_eq!(p.status, StatusCode::SERVICE_UNAVAILABLE);
            assert!(p.detail.contains("read-only"), "{}", p.detail);
            let response = p.into_response();
            assert_eq!(response.headers()[header::RETRY_AFTER], "30");
            let other = sqlx::query("SELECT * FROM missing")
                .execute(&mut db)
                .await
                .unwrap_err();
            assert_eq!(
                Problem::from(other).status,
                StatusCode::INTERNAL_SERVER_ERROR
            );
        });
    }
}
