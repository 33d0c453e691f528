//! A job's results: a sweep's polar (static beside dynamic, as `dpcap sweep`; `polar.rs`), a
//! Level 3 study's report (`level3.rs`), an operability question's answer (`operability.rs`), a design study's report (`study.rs`), the
//! comparison of two sweeps (`compare.rs`), the finished cases (`cases.rs`) and the recorded time
//! series (`timeseries.rs`), as JSON or CSV; what they share (`?format=`, Parquet bodies) is
//! `formats.rs`.

mod cases;
mod compare;
mod formats;
mod level3;
mod operability;
mod polar;
pub(crate) mod study;
mod timeseries;

use axum::Router;
use axum::routing::get;

use crate::service::state::Shared;

pub use cases::{__path_job_cases, CaseDoc, CasesFormat};
pub use compare::__path_compare_jobs;
pub use level3::__path_job_level3;
pub use operability::__path_job_operability;
pub use polar::__path_job_polar;
pub use study::__path_job_study;
pub use timeseries::{__path_case_timeseries, __path_job_timeseries};

pub fn router() -> Router<Shared> {
    Router::new()
        .route("/api/v1/jobs/{id}/polar", get(polar::job_polar))
        .route("/api/v1/jobs/{id}/level3", get(level3::job_level3))
        .route(
            "/api/v1/jobs/{id}/operability",
            get(operability::job_operability),
        )
        .route("/api/v1/jobs/{id}/study", get(study::job_study))
        .route("/api/v1/jobs/{id}/cases", get(cases::job_cases))
        .route(
            "/api/v1/jobs/{id}/cases/{case}/timeseries",
            get(timeseries::case_timeseries),
        )
        .route(
            "/api/v1/jobs/{id}/timeseries",
            get(timeseries::job_timeseries),
        )
        .route("/api/v1/jobs/{a}/compare/{b}", get(compare::compare_jobs))
}
