//! The process-wide cache of the free-floor tables (`freespace`, `headed`): a table depends on
//! the robot, the step set and its own size, not on the scene, so a process planning many rooms
//! builds each one once. A hit returns exactly the table a build would (the key is the whole
//! spec), so planning stays deterministic.

use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

/// Complete tables kept per kind (each a few MB at most).
const CACHED: usize = 4;

/// Tables by spec, most recent last.
pub(super) struct TableCache<S, T> {
    slots: Mutex<Vec<(S, Arc<T>)>>,
}

impl<S: PartialEq + Clone, T> TableCache<S, T> {
    /// An empty cache (for a `static`).
    pub(super) const fn new() -> Self {
        Self { slots: Mutex::new(Vec::new()) }
    }

    /// The slots, locked. A poisoned lock only means another thread panicked while holding it:
    /// the tables in it are complete or absent, never half-written, so the cache is still usable.
    fn lock(&self) -> MutexGuard<'_, Vec<(S, Arc<T>)>> {
        self.slots.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// The table kept for `spec`, if any.
    pub(super) fn find(&self, spec: &S) -> Option<Arc<T>> {
        self.lock().iter().find(|(k, _)| k == spec).map(|(_, t)| Arc::clone(t))
    }

    /// Keeps `table` for `spec` (a complete one: a table cut short by its budget is only
    /// valid for the search that built it), dropping the oldest past [`CACHED`].
    pub(super) fn keep(&self, spec: &S, table: &Arc<T>) {
        let mut slots = self.lock();
        if slots.len() >= CACHED {
            slots.remove(0);
        }
        slots.push((spec.clone(), Arc::clone(table)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_most_recent_tables_by_spec() {
        static C: TableCache<u32, String> = TableCache::new();
        for k in 0..6u32 {
            C.keep(&k, &Arc::new(format!("t{k}")));
        }
        assert!(C.find(&0).is_none() && C.find(&1).is_none());
        assert_eq!(C.find(&5).as_deref().map(String::as_str), Some("t5"));
        assert_eq!(C.find(&2).as_deref().map(String::as_str), Some("t2"));
    }
}
