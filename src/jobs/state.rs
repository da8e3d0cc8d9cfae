use crate::render::Stats;
use serde::Serialize;
use uuid::Uuid;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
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

#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Timings {
    /// Time spent waiting in the queue (so far, while queued).
    pub queued_ms: u64,
    /// Time spent rendering (so far, while running); null before the render starts.
    pub render_ms: Option<u64>,
}

/// What a client sees of a job at one moment.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JobSnapshot {
    pub id: Uuid,
    pub status: JobState,
    /// Fraction of the image rendered, 0..1.
    pub progress: f64,
    /// 1 = the next job to start; null unless queued.
    pub queue_position: Option<usize>,
    pub timings: Timings,
    /// Rays cast and branch terminations (complete once the job is done).
    pub stats: Stats,
    pub error: Option<String>,
    pub width: u32,
    pub height: u32,
}
