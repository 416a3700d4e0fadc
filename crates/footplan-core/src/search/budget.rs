//! The node and time budget of a search, checked in one place.

use std::time::Instant;

/// Which part of a [`Budget`] ran out.
///
/// ```
/// assert_ne!(footplan_core::search::Exhausted::Nodes, footplan_core::search::Exhausted::Time);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exhausted {
    /// The node budget.
    Nodes,
    /// The clock.
    Time,
}

/// A node budget and a wall-clock deadline. Once either runs out the budget stays exhausted
/// (until [`Budget::restore`]) and says which ran out.
///
/// ```
/// use footplan_core::search::{Budget, Exhausted};
/// let mut b = Budget::new(Some(10), None);
/// assert!(!b.check(9, true));
/// assert!(b.check(10, false));
/// assert_eq!(b.exhausted(), Some(Exhausted::Nodes));
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Budget {
    max_nodes: Option<usize>,
    timeout_ms: Option<f64>,
    started: Instant,
    exhausted: Option<Exhausted>,
}

impl Budget {
    /// A budget of `max_nodes` nodes and `timeout_ms` milliseconds from now.
    ///
    /// ```
    /// assert!(footplan_core::search::Budget::new(None, None).exhausted().is_none());
    /// ```
    pub fn new(max_nodes: Option<usize>, timeout_ms: Option<f64>) -> Self {
        Self::starting_at(max_nodes, timeout_ms, Instant::now())
    }

    /// A budget whose clock started at `started`.
    ///
    /// ```
    /// let b = footplan_core::search::Budget::starting_at(None, Some(1e9), std::time::Instant::now());
    /// assert!(!b.past_deadline());
    /// ```
    pub fn starting_at(max_nodes: Option<usize>, timeout_ms: Option<f64>, started: Instant) -> Self {
        Self { max_nodes, timeout_ms, started, exhausted: None }
    }

    /// True once exhausted. Otherwise tests `nodes` against the node budget, and the clock
    /// when `clock_due` (callers read the clock only every so many units of work).
    ///
    /// ```
    /// let mut b = footplan_core::search::Budget::new(None, Some(1e9));
    /// assert!(!b.check(1_000_000, true));
    /// ```
    pub fn check(&mut self, nodes: usize, clock_due: bool) -> bool {
        if self.exhausted.is_some() {
            return true;
        }
        if self.max_nodes.is_some_and(|m| nodes >= m) {
            self.exhausted = Some(Exhausted::Nodes);
        } else if clock_due && self.past_deadline() {
            self.exhausted = Some(Exhausted::Time);
        }
        self.exhausted.is_some()
    }

    /// Claims room for `planned` more nodes beyond `nodes`: false (and exhausted) when the
    /// node budget cannot hold them, so a search ends instead of generating what it would
    /// discard.
    ///
    /// ```
    /// let mut b = footplan_core::search::Budget::new(Some(100), None);
    /// assert!(b.reserve(10, 50.0));
    /// assert!(!b.reserve(60, 50.0));
    /// ```
    pub fn reserve(&mut self, nodes: usize, planned: f64) -> bool {
        if let Some(max) = self.max_nodes
            && nodes as f64 + planned > max as f64
        {
            self.exhausted = Some(Exhausted::Nodes);
            return false;
        }
        true
    }

    /// True when a deadline was set and has passed (does not mark the budget exhausted).
    ///
    /// ```
    /// assert!(!footplan_core::search::Budget::new(None, None).past_deadline());
    /// ```
    pub fn past_deadline(&self) -> bool {
        self.timeout_ms.is_some_and(|t| self.elapsed_ms() > t)
    }

    /// Milliseconds since the clock started.
    ///
    /// ```
    /// assert!(footplan_core::search::Budget::new(None, None).elapsed_ms() >= 0.0);
    /// ```
    pub fn elapsed_ms(&self) -> f64 {
        self.started.elapsed().as_secs_f64() * 1e3
    }

    /// What ran out, if anything.
    ///
    /// ```
    /// assert_eq!(footplan_core::search::Budget::new(Some(1), None).exhausted(), None);
    /// ```
    pub fn exhausted(&self) -> Option<Exhausted> {
        self.exhausted
    }

    /// Sets what ran out back to `state` (a pass after the search that must not turn a
    /// finished search into an exhausted one).
    ///
    /// ```
    /// let mut b = footplan_core::search::Budget::new(Some(1), None);
    /// b.check(5, false);
    /// b.restore(None);
    /// assert!(b.exhausted().is_none());
    /// ```
    pub fn restore(&mut self, state: Option<Exhausted>) {
        self.exhausted = state;
    }
}
