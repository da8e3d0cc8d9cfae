use crate::render::Stats;
use serde::{Deserialize, Serialize};
use uuid::Uuid;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum JobState {
    Queued,
    Running,
    Done,
    Failed,
    Cancelled,
}

impl JobState {
    pub fn is_terminal(self) -> bool {
        matches!(
            self,
            JobState::Done | JobState::Failed | JobState::Cancelled
        )
    }
    pub const ALL: [JobState; 5] = [
        JobState::Queued,
        JobState::Running,
        JobState::Done,
        JobState::Failed,
        JobState::Cancelled,
    ];
    pub fn as_str(self) -> &'static str {
        match self {
            JobState::Queued => "queued",
            JobState::Running => "running",
            JobState::Done => "done",
            JobState::Failed => "failed",
            JobState::Cancelled => "cancelled",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Timings {
    /// Time spent waiting in the queue (so far, while queued).
    pub queued_ms: u64,
    /// Time spent rendering (so far, while running); null before the render starts.
    pub render_ms: Option<u64>,
}

/// Why a job failed or was stopped by the server, as a machine-readable code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ErrorCode {
    /// It cast more rays than its budget (render.max_rays or --max-rays-per-job).
    BudgetExceeded,
    /// It ran past --max-render-secs.
    WallTimeExceeded,
    /// The renderer failed (a fault of the server).
    RenderFailed,
    /// The server shut down before it finished.
    ShuttingDown,
    /// Its scene is past the server's limits: a stored job read back by a server restarted
    /// with lower limits.
    LimitExceeded,
}

impl ErrorCode {
    pub fn as_str(self) -> &'static str {
        match self {
            ErrorCode::BudgetExceeded => "budget_exceeded",
            ErrorCode::WallTimeExceeded => "wall_time_exceeded",
            ErrorCode::RenderFailed => "render_failed",
            ErrorCode::ShuttingDown => "shutting_down",
            ErrorCode::LimitExceeded => "limit_exceeded",
        }
    }
}

/// What a client sees of a job at one moment (the API's `Job`, with `links` beside it).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[schemars(rename = "Job")]
pub struct JobSnapshot {
    pub id: Uuid,
    pub status: JobState,
    /// Fraction of the image rendered, 0..1.
    #[schemars(range(min = 0.0, max = 1.0))]
    pub progress: f64,
    /// 1 = the next job to start in its lane (the order it would start them now: time waited
    /// over ray bound, highest first); null unless queued, and always null with --redis (one
    /// queue for every node's jobs).
    #[schemars(range(min = 1))]
    pub queue_position: Option<usize>,
    /// An upper bound on the rays the render casts (pixels × samples × the largest ray tree
    /// × rays per node): jobs under --short-job-rays wait and render in a lane of their own.
    #[schemars(range(min = 0.0))]
    pub estimated_max_rays: f64,
    pub timings: Timings,
    /// Rays cast and branch terminations: those counted so far while it runs, all of them
    /// once it is done.
    pub stats: Stats,
    pub error: Option<String>,
    /// Why it failed (or the server stopped it): budget_exceeded, wall_time_exceeded,
    /// render_failed, shutting_down; null otherwise.
    pub error_code: Option<ErrorCode>,
    #[schemars(range(min = 1))]
    pub width: u32,
    #[schemars(range(min = 1))]
    pub height: u32,
    /// Answered from the result cache (the same scene, rendered before by this renderer).
    pub cached: bool,
    /// What the scene's readers skipped or did not use (a degenerate NFF polygon, an OBJ's
    /// texture coordinates): the scene renders without it.
    #[serde(default)]
    pub warnings: Vec<crate::scene::Warning>,
}

/// The data of a job's `progress` event (`GET /v1/renders/{id}/events`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Progress {
    pub id: Uuid,
    pub status: JobState,
    /// Fraction of the image rendered, 0..1.
    pub progress: f64,
    pub queue_position: Option<usize>,
    /// Rays cast so far.
    pub stats: Stats,
}

/// The answer of `POST /v1/validate` for a scene that compiles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Validation {
    pub valid: bool,
    pub width: u32,
    pub height: u32,
    /// The upper bound on the rays a render casts (as the job's `estimated_max_rays`).
    pub estimated_max_rays: f64,
    /// What the scene's readers skipped or did not use.
    pub warnings: Vec<crate::scene::Warning>,
}
