//! The node and time budget of a search, checked in one place.

use std::sync::OnceLock;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// When [`cancel_all`] was last called, in nanoseconds after [`clock_base`] (0: never). A
/// budget whose clock started before that instant counts as cancelled — so a plan still
/// building its obstacle index when Ctrl-C arrives is cancelled too.
static CANCELLED_AT: AtomicU64 = AtomicU64::new(0);

fn clock_base() -> Instant {
    static BASE: OnceLock<Instant> = OnceLock::new();
    *BASE.get_or_init(Instant::now)
}

/// Stops every plan running in this process at its next budget check (within about a
/// millisecond of search): each returns its best plan so far with status `budget_exhausted`.
/// Plans started afterwards are not affected. This is what Ctrl-C in the command line and in
/// Python calls.
///
/// ```
/// use footplan_core::search::{cancel_all, Budget, Exhausted};
/// let mut b = Budget::new(None, None);
/// cancel_all();
/// assert!(b.check(0, false));
/// assert_eq!(b.exhausted(), Some(Exhausted::Cancelled));
/// assert!(!Budget::new(None, None).check(0, false));
/// ```
pub fn cancel_all() {
    let base = clock_base();
    let at = u64::try_from(base.elapsed().as_nanos()).unwrap_or(u64::MAX).max(1);
    CANCELLED_AT.fetch_max(at, Ordering::SeqCst);
}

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
    /// [`cancel_all`] was called.
    Cancelled,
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
        clock_base();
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
        } else if self.cancelled() {
            self.exhausted = Some(Exhausted::Cancelled);
        } else if clock_due && self.past_deadline() {
            self.exhausted = Some(Exhausted::Time);
        }
        self.exhausted.is_some()
    }

    /// True once [`cancel_all`] was called after this budget's clock started (one atomic
    /// load while nothing was cancelled).
    ///
    /// ```
    /// assert!(!footplan_core::search::Budget::new(None, None).cancelled());
    /// ```
    pub fn cancelled(&self) -> bool {
        let at = CANCELLED_AT.load(Ordering::Relaxed);
        at != 0 && clock_base() + Duration::from_nanos(at) >= self.started
    }

    /// The instant the clock runs out, if there is a time budget.
    ///
    /// ```
    /// assert!(footplan_core::search::Budget::new(None, Some(5.0)).deadline().is_some());
    /// ```
    pub fn deadline(&self) -> Option<Instant> {
        self.timeout_ms.map(|t| self.started + Duration::from_secs_f64((t / 1e3).clamp(0.0, 1e9)))
    }

    /// How many more nodes the node budget holds beyond `nodes` (`None`: no node budget).
    ///
    /// ```
    /// assert_eq!(footplan_core::search::Budget::new(Some(10), None).remaining_nodes(4), Some(6));
    /// ```
    pub fn remaining_nodes(&self, nodes: usize) -> Option<usize> {
        self.max_nodes.map(|m| m.saturating_sub(nodes))
    }

    /// Marks the budget exhausted by `what` (a phase that found out on its own, e.g. a scan
    /// that passed the deadline), unless it already is.
    ///
    /// ```
    /// use footplan_core::search::{Budget, Exhausted};
    /// let mut b = Budget::new(None, Some(1.0));
    /// b.mark(Exhausted::Time);
    /// assert_eq!(b.exhausted(), Some(Exhausted::Time));
    /// ```
    pub fn mark(&mut self, what: Exhausted) {
        self.exhausted.get_or_insert(what);
    }

    /// The clock or a cancellation, checked now: true (and exhausted) when either ran out.
    /// For loops that generate many cheap items between node checks.
    ///
    /// ```
    /// let mut b = footplan_core::search::Budget::new(None, None);
    /// assert!(!b.interrupted());
    /// ```
    pub fn interrupted(&mut self) -> bool {
        if self.exhausted.is_some_and(|e| e != Exhausted::Nodes) {
            return true;
        }
        if self.cancelled() {
            self.mark(Exhausted::Cancelled);
        } else if self.past_deadline() {
            self.mark(Exhausted::Time);
        }
        self.exhausted.is_some_and(|e| e != Exhausted::Nodes)
    }

    /// True when the node budget can hold `planned` more nodes beyond `nodes` (always, without a
    /// node budget). It marks nothing: a search drops the one piece of work that does not fit
    /// (a walk kilometres long) and goes on with the rest.
    ///
    /// ```
    /// let b = footplan_core::search::Budget::new(Some(100), None);
    /// assert!(b.fits(10, 50.0));
    /// assert!(!b.fits(60, 50.0));
    /// assert!(b.exhausted().is_none());
    /// ```
    pub fn fits(&self, nodes: usize, planned: f64) -> bool {
        self.max_nodes.is_none_or(|max| nodes as f64 + planned <= max as f64)
    }

    /// True when a deadline was set and has passed, or the plan was cancelled (does not mark
    /// the budget exhausted).
    ///
    /// ```
    /// assert!(!footplan_core::search::Budget::new(None, None).past_deadline());
    /// ```
    pub fn past_deadline(&self) -> bool {
        self.timeout_ms.is_some_and(|t| self.elapsed_ms() > t) || self.cancelled()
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
