//! CPU work of a request (parsing, compiling, tracing one pixel) run off the async workers.

use super::AppState;
use super::error::ApiError;

/// Run CPU work (parsing, compiling, tracing one pixel) off the async workers.
pub async fn blocking<T: Send + 'static>(
    f: impl FnOnce() -> T + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(f).await.map_err(|e| {
        if e.is_panic() {
            ApiError::Internal("the request's worker panicked".into())
        } else {
            ApiError::Internal(e.to_string())
        }
    })
}

/// Parse and compile, or build a ray tree, off the async workers, at most `COMPILE_SLOTS` at
/// a time.
pub async fn compiling<T: Send + 'static>(
    state: &AppState,
    f: impl FnOnce() -> T + Send + 'static,
) -> Result<T, ApiError> {
    let _permit = state
        .compile_slots
        .acquire()
        .await
        .map_err(|e| ApiError::Internal(e.to_string()))?;
    blocking(f).await
}
