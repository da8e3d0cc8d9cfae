//! What a command can fail with, and the exit code each failure gives.

use crate::formats::load::LoadError;
use crate::scene::SceneError;

#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{file}: {source}")]
    Scene { file: String, source: SceneError },
    #[error("{file}: {source}")]
    Nff {
        file: String,
        source: crate::formats::nff::NffError,
    },
    #[error("{0}")]
    Usage(String),
    /// Scenes that `validate` found invalid (their errors already printed).
    #[error("{0}")]
    Invalid(String),
    #[error("{0}")]
    Other(String),
}

impl CliError {
    /// 2 for input the user must fix, 1 for everything else.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Scene { .. }
            | CliError::Nff { .. }
            | CliError::Usage(_)
            | CliError::Invalid(_) => 2,
            _ => 1,
        }
    }
}

impl CliError {
    /// A failure to load scene file `file`, as the command line reports it.
    pub fn load(file: &std::path::Path, e: LoadError) -> CliError {
        let file = file.display().to_string();
        match e {
            LoadError::Io { path, source } => CliError::Io { path, source },
            LoadError::Nff(source) => CliError::Nff { file, source },
            LoadError::Scene(source) => CliError::Scene { file, source },
        }
    }
}

impl From<crate::jobs::JobError> for CliError {
    /// A job the command line submitted (`render --redis`) that the backend refused, lost or
    /// could not reach.
    fn from(e: crate::jobs::JobError) -> Self {
        CliError::Other(e.to_string())
    }
}
