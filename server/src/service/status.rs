//! The states and kinds of jobs and cases, as the API answers them and SQLite stores them (the
//! `CHECK` constraints of `migrations/0002_jobs.sql` and `0006_level3_jobs.sql`, `0008_operability.sql`, `0009_study_jobs.sql` list the same words).

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

/// What a job runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, sqlx::Type, ToSchema)]
#[serde(rename_all = "snake_case")]
#[sqlx(rename_all = "snake_case")]
pub enum JobKind {
    /// A wind speed x direction grid, or an adaptive search per direction.
    Sweep,
    /// One time-domain run.
    Scenario,
    /// A DNV-ST-0111 Level 3 study: a search per direction and condition.
    Level3,
    /// Operability over a hindcast: chunks of hours per condition.
    Operability,
    /// A design study: one case per variant of the vessel.
    Study,
}

impl JobKind {
    pub fn as_str(self) -> &'static str {
        match self {
            JobKind::Sweep => "sweep",
            JobKind::Scenario => "scenario",
            JobKind::Level3 => "level3",
            JobKind::Operability => "operability",
            JobKind::Study => "study",
        }
    }
}

/// Where a job is in its life.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, sqlx::Type, ToSchema)]
#[serde(rename_all = "snake_case")]
#[sqlx(rename_all = "snake_case")]
pub enum JobStatus {
    Queued,
    Running,
    Done,
    Failed,
    Cancelled,
}

impl JobStatus {
    /// A job in a terminal state never changes again.
    pub fn is_terminal(self) -> bool {
        matches!(
            self,
            JobStatus::Done | JobStatus::Failed | JobStatus::Cancelled
        )
    }

    pub fn as_str(self) -> &'static str {
        match self {
            JobStatus::Queued => "queued",
            JobStatus::Running => "running",
            JobStatus::Done => "done",
            JobStatus::Failed => "failed",
            JobStatus::Cancelled => "cancelled",
        }
    }
}

impl std::fmt::Display for JobStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Where a case is in the queue.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, sqlx::Type, ToSchema)]
#[serde(rename_all = "snake_case")]
#[sqlx(rename_all = "snake_case")]
pub enum CaseStatus {
    Queued,
    Leased,
    Done,
}

impl CaseStatus {
    /// A done case keeps its one stored result.
    pub fn is_terminal(self) -> bool {
        self == CaseStatus::Done
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_words_are_the_ones_the_schema_checks() {
        let words = |v: serde_json::Value| v.as_str().map(str::to_string);
        for s in [
            JobStatus::Queued,
            JobStatus::Running,
            JobStatus::Done,
            JobStatus::Failed,
            JobStatus::Cancelled,
        ] {
            assert_eq!(
                words(serde_json::to_value(s).unwrap()).as_deref(),
                Some(s.as_str())
            );
        }
        assert!(JobStatus::Cancelled.is_terminal() && !JobStatus::Running.is_terminal());
        assert_eq!(
            serde_json::to_value(JobKind::Scenario).unwrap(),
            JobKind::Scenario.as_str()
        );
        assert!(serde_json::from_str::<JobKind>("\"mission\"").is_err());
    }
}
