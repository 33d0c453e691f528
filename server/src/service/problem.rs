//! RFC 9457 problem details: every error the API returns, as `application/problem+json`.

use axum::Json;
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use dpcap_shared::validation::ValidationErrors;
use serde::Serialize;

#[derive(Debug, Serialize)]
pub struct FieldProblem {
    pub field: String,
    pub reason: String,
}

/// An API error: status, title, detail, and the invalid fields when there are any.
#[derive(Debug)]
pub struct Problem {
    pub status: StatusCode,
    pub title: &'static str,
    pub detail: String,
    pub errors: Vec<FieldProblem>,
}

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
        let reason = reason.into();
        Problem {
            status: StatusCode::UNPROCESSABLE_ENTITY,
            title: "invalid input",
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

    /// 500 that says what failed without leaking internals to the log only.
    pub fn internal(detail: impl std::fmt::Display) -> Problem {
        tracing::error!("internal error: {detail}");
        Problem::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal error",
            detail.to_string(),
        )
    }
}

impl From<sqlx::Error> for Problem {
    fn from(e: sqlx::Error) -> Problem {
        Problem::internal(format!("database: {e}"))
    }
}

#[derive(Serialize)]
struct Body<'a> {
    #[serde(rename = "type")]
    kind: &'a str,
    title: &'a str,
    status: u16,
    detail: &'a str,
    #[serde(skip_serializing_if = "<[FieldProblem]>::is_empty")]
    errors: &'a [FieldProblem],
}

impl IntoResponse for Problem {
    fn into_response(self) -> Response {
        let body = Body {
            kind: "about:blank",
            title: self.title,
            status: self.status.as_u16(),
            detail: &self.detail,
            errors: &self.errors,
        };
        let mut response = (self.status, Json(body)).into_response();
        response.headers_mut().insert(
            header::CONTENT_TYPE,
            header::HeaderValue::from_static("application/problem+json"),
        );
        response
    }
}
