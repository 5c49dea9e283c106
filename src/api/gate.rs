//! Load shedding: a bounded number of calculations in flight, a bounded queue in front of
//! them, and a time limit per request. Past the queue a request is refused at once (503 with
//! `Retry-After`) rather than waiting in an unbounded line.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

use tokio::sync::{OwnedSemaphorePermit, Semaphore};
use tokio::time::Instant;

use super::error::ApiError;

/// Admission to the calculation pool.
#[derive(Debug)]
pub struct Gate {
    permits: Arc<Semaphore>,
    max_in_flight: usize,
    waiting: AtomicUsize,
    max_queue: usize,
    request_timeout: Duration,
}

/// Decrements the queue count when a waiting request leaves the queue, also when its client
/// goes away.
struct Waiting<'a>(&'a AtomicUsize);

impl Drop for Waiting<'_> {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::SeqCst);
    }
}

impl Gate {
    /// A gate for `max_in_flight` calculations at once (at least 1), `max_queue` waiting, each
    /// request limited to `request_timeout`.
    pub fn new(max_in_flight: usize, max_queue: usize, request_timeout: Duration) -> Self {
        let max_in_flight = max_in_flight.max(1);
        Self {
            permits: Arc::new(Semaphore::new(max_in_flight)),
            max_in_flight,
            waiting: AtomicUsize::new(0),
            max_queue,
            request_timeout,
        }
    }

    /// Calculations running now.
    pub fn in_flight(&self) -> usize {
        self.max_in_flight - self.permits.available_permits()
    }

    /// Requests waiting for a place now.
    pub fn queued(&self) -> usize {
        self.waiting.load(Ordering::SeqCst)
    }

    /// Runs `work` on tokio's blocking pool once a place is free, within the time limit,
    /// which counts from the request's arrival at the gate.
    /// Refuses at once (503) when the queue is full; a panic in `work` becomes a 500 without
    /// details. A calculation past the time limit is answered with a 503 and finishes in the
    /// background, still holding its place, so the pool is never oversubscribed.
    pub async fn run<T: Send + 'static>(
        &self,
        work: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
    ) -> Result<T, ApiError> {
        // One limit for the whole request: the wait for a place counts against it too.
        let deadline = Instant::now() + self.request_timeout;
        let permit = self.enter(deadline).await?;
        let task = tokio::task::spawn_blocking(move || {
            let _place = permit;
            work()
        });
        match tokio::time::timeout_at(deadline, task).await {
            Err(_) => Err(ApiError::TimedOut(self.request_timeout)),
            Ok(joined) => joined.unwrap_or_else(|error| {
                tracing::error!(%error, "calculation task failed");
                Err(ApiError::Internal)
            }),
        }
    }

    async fn enter(&self, deadline: Instant) -> Result<OwnedSemaphorePermit, ApiError> {
        if let Ok(permit) = self.permits.clone().try_acquire_owned() {
            return Ok(permit);
        }
        let _waiting = Waiting(&self.waiting);
        if self.waiting.fetch_add(1, Ordering::SeqCst) >= self.max_queue {
            return Err(ApiError::Overloaded);
        }
        let wait = self.permits.clone().acquire_owned();
        match tokio::time::timeout_at(deadline, wait).await {
            Err(_) => Err(ApiError::TimedOut(self.request_timeout)),
            Ok(permit) => permit.map_err(|_| ApiError::Internal),
        }
    }
}
