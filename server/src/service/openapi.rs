//! The OpenAPI 3.1 description of the API, served at `/api/openapi.json` (utoipa).

use axum::Json;
use utoipa::OpenApi;

#[derive(OpenApi)]
#[openapi(info(title = "dpcap", description = "DP capability sweeps and scenarios"))]
pub struct ApiDoc;

pub async fn serve() -> Json<utoipa::openapi::OpenApi> {
    Json(ApiDoc::openapi())
}
