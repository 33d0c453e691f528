//! The bearer token: mutating calls carry `Authorization: Bearer <token>` when the server was
//! given one; reads stay open (the server listens on loopback unless its operator says
//! otherwise). Compared in constant time.

use std::sync::Arc;

use axum::extract::State;
use axum::http::{HeaderValue, Method, StatusCode, header};
use axum::response::{IntoResponse, Response};
use subtle::ConstantTimeEq;

use super::problem::Problem;
use super::state::AppState;

pub async fn require_token(
    State(s): State<Arc<AppState>>,
    request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    // the methods the API changes data with; any other is answered by the router (405)
    let mutating = matches!(
        *request.method(),
        Method::POST | Method::PUT | Method::DELETE
    );
    if let (Some(token), true) = (&s.token, mutating) {
        let given = request
            .headers()
            .get(header::AUTHORIZATION)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.strip_prefix("Bearer "));
        let matches = given.is_some_and(|g| bool::from(g.as_bytes().ct_eq(token.as_bytes())));
        if !matches {
            let mut response = Problem::new(
                StatusCode::UNAUTHORIZED,
                "unauthorized",
                "this call changes data: send the server's token as `Authorization: Bearer <token>`",
            )
            .into_response();
            response
                .headers_mut()
                .insert(header::WWW_AUTHENTICATE, HeaderValue::from_static("Bearer"));
            return response;
        }
    }
    next.run(request).await
}
