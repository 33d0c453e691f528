//! Extractors whose rejections are problem+json naming what was wrong: path and query parameters
//! (400 when a parameter does not parse), and request bodies read as JSON text for a typed parse
//! that names the offending field.

use axum::body::Bytes;
use axum::extract::rejection::{BytesRejection, PathRejection, QueryRejection};
use axum::extract::{FromRequest, FromRequestParts, RawPathParams};
use axum::http::StatusCode;
use axum::http::request::Parts;
use serde::de::DeserializeOwned;

use super::problem::Problem;

/// Path parameters; one that does not parse (`/jobs/abc`) is a 400 naming it.
pub struct Path<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned + Send> FromRequestParts<S> for Path<T> {
    type Rejection = Problem;

    async fn from_request_parts(parts: &mut Parts, state: &S) -> Result<Self, Problem> {
        match axum::extract::Path::<T>::from_request_parts(parts, state).await {
            Ok(axum::extract::Path(value)) => Ok(Path(value)),
            Err(rejection) => {
                let names: Vec<String> = RawPathParams::from_request_parts(parts, state)
                    .await
                    .map(|raw| raw.iter().map(|(name, _)| name.to_string()).collect())
                    .unwrap_or_default();
                Err(path_problem(rejection, &names))
            }
        }
    }
}

/// The problem of a path that does not parse, naming the parameter (`names`: the route's, in
/// order).
fn path_problem(rejection: PathRejection, names: &[String]) -> Problem {
    use axum::extract::path::ErrorKind;
    let PathRejection::FailedToDeserializePathParams(e) = rejection else {
        return Problem::new(rejection.status(), "bad request", rejection.body_text());
    };
    let kind = e.into_kind();
    let name = match &kind {
        ErrorKind::ParseErrorAtKey { key, .. } | ErrorKind::InvalidUtf8InPathParam { key } => {
            key.clone()
        }
        ErrorKind::ParseErrorAtIndex { index, .. } => {
            names.get(*index).cloned().unwrap_or_default()
        }
        _ if names.len() == 1 => names[0].clone(),
        _ => String::new(),
    };
    let name = if name.is_empty() {
        "path".to_string()
    } else {
        name
    };
    Problem::field_with_status(StatusCode::BAD_REQUEST, &name, kind.to_string())
}

/// Query parameters; a value that does not parse is a 422 naming it (as one out of its range).
#[derive(FromRequestParts)]
#[from_request(via(axum::extract::Query), rejection(Problem))]
pub struct Query<T>(pub T);

impl From<QueryRejection> for Problem {
    fn from(r: QueryRejection) -> Problem {
        // "Failed to deserialize query string: NAME: REASON"
        let text = r.body_text();
        let detail = text
            .split_once("query string: ")
            .map_or(text.as_str(), |(_, rest)| rest);
        Problem::from_field_message(detail, "query")
    }
}

/// A request body as bytes; too large or unreadable is problem+json too.
pub struct RawBody(pub Bytes);

impl<S: Send + Sync> FromRequest<S> for RawBody {
    type Rejection = Problem;

    async fn from_request(req: axum::extract::Request, state: &S) -> Result<Self, Problem> {
        Bytes::from_request(req, state)
            .await
            .map(RawBody)
            .map_err(Problem::from)
    }
}

impl From<BytesRejection> for Problem {
    fn from(r: BytesRejection) -> Problem {
        let title = if r.status() == StatusCode::PAYLOAD_TOO_LARGE {
            "payload too large"
        } else {
            "bad request"
        };
        Problem::new(r.status(), title, r.body_text())
    }
}

/// The body as text that is well-formed JSON (400 otherwise), for a typed parse that names fields.
pub fn json_text(body: &[u8]) -> Result<&str, Problem> {
    let text =
        std::str::from_utf8(body).map_err(|_| Problem::bad_request("the body is not UTF-8"))?;
    if let Err(e) = serde_json::from_str::<serde::de::IgnoredAny>(text) {
        return Err(Problem::bad_request(format!("malformed JSON: {e}")));
    }
    Ok(text)
}

/// A typed document from JSON text; errors (422) name the field by its path.
pub fn parse_typed<T: DeserializeOwned>(text: &str) -> Result<T, Problem> {
    let de = &mut serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        Problem::field(
            if path == "." { "body" } else { &path },
            e.inner().to_string(),
        )
    })
}

/// A typed JSON body: malformed JSON is a 400, a document of the wrong shape a 422 naming the
/// field; an empty body (or `null`) is the type's default.
pub struct JsonBody<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned + Default> FromRequest<S> for JsonBody<T> {
    type Rejection = Problem;

    async fn from_request(req: axum::extract::Request, state: &S) -> Result<Self, Problem> {
        let RawBody(body) = RawBody::from_request(req, state).await?;
        if body.iter().all(u8::is_ascii_whitespace) {
            return Ok(JsonBody(T::default()));
        }
        let parsed: Option<T> = parse_typed(json_text(&body)?)?;
        Ok(JsonBody(parsed.unwrap_or_default()))
    }
}
