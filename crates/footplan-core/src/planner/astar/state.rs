//! The A*'s lattice state: the open-list entry and its order, the node, the state-table cell
//! and its hasher, and the per-step movement bounds behind the heuristic.

use std::cmp::Ordering;
use std::hash::{BuildHasherDefault, Hasher};

use crate::footstep::{Stance, StepKind};
use crate::geometry::{Foot, Pose2};
use crate::search::{Linked, NodeId};

/// Order of the open list: smallest f first, then the deeper node (larger g), then the older
/// node, so equal-f plateaus are left quickly and runs are deterministic.
#[derive(Debug, Clone, Copy)]
pub(super) struct Open {
    pub(super) f: f64,
    pub(super) g: u32,
    pub(super) idx: NodeId,
}

impl PartialEq for Open {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Open {}
impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Open {
    // BinaryHeap is a max-heap: "greater" means "pop first".
    fn cmp(&self, o: &Self) -> Ordering {
        o.f.total_cmp(&self.f).then(self.g.cmp(&o.g)).then(o.idx.cmp(&self.idx))
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum State {
    Open,
    Closed,
    /// Superseded by a cheaper node in the same cell.
    Stale,
    /// A complete plan: the goal stance was reached by its closing steps.
    Terminal,
}

#[derive(Debug, Clone, Copy)]
pub(super) struct Node {
    pub(super) stance: Stance,
    /// The foot placed last, which stands while the other swings.
    pub(super) support: Foot,
    pub(super) g: u32,
    pub(super) parent: Option<NodeId>,
    pub(super) state: State,
    /// How the support foot got to its pose (meaningless for roots and terminals).
    pub(super) kind: StepKind,
    /// Terminal nodes: index of their closing steps in `Search::closings`.
    pub(super) extra: Option<u32>,
}

impl Linked for Node {
    fn parent(&self) -> Option<NodeId> {
        self.parent
    }
}

/// A state-table entry: the best node of a lattice cell, its cost and whether it is closed,
/// so duplicate successors are rejected without touching the node arena.
#[derive(Debug, Clone, Copy)]
pub(super) struct Cell {
    pub(super) idx: NodeId,
    pub(super) g: u32,
    pub(super) closed: bool,
}

/// Hasher for the packed lattice keys: one multiply-xorshift round (the splitmix64
/// finaliser). A bare multiply would leave the low bits, which pick the bucket, depending on
/// the low key bits only (foot, heading, y), and x would never spread the table.
#[derive(Default, Clone, Copy)]
pub(super) struct KeyHasher(u64);

impl Hasher for KeyHasher {
    fn finish(&self) -> u64 {
        crate::footstep::mix64(self.0)
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = self.0.rotate_left(8) ^ u64::from(b);
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 ^= v;
    }
}

pub(super) type Table = std::collections::HashMap<u64, Cell, BuildHasherDefault<KeyHasher>>;

/// Largest body-centre displacement and body-heading change of one set step: |a − b⁻¹| / 2
/// and |a.θ + b.θ| / 2 over every placement `a` from a stance foot and every way `b` that foot
/// was put down (a set placement from the other foot, or the side-by-side start).
pub(super) fn max_displacement(moves: &[Vec<(Pose2, bool)>; 2], w: f64) -> (f64, f64) {
    let beside = |f: Foot| (Pose2::new(0.0, -f.side() * w, 0.0), false);
    let (mut disp, mut turn): (f64, f64) = (0.0, 0.0);
    for support in [Foot::Left, Foot::Right] {
        let other = support.other();
        let a_set = moves[support as usize].iter().copied().chain(std::iter::once(beside(support)));
        for (a, a_high) in a_set {
            // A high step costs an enhanced step at least: bound its movement per unit cost.
            let cost = if a_high { f64::from(StepKind::Enhanced.cost()) } else { 1.0 };
            let b_set = moves[other as usize].iter().copied().chain(std::iter::once(beside(other)));
            for (b, _) in b_set {
                let bi = b.inverse();
                disp = disp.max(((a.x - bi.x).powi(2) + (a.y - bi.y).powi(2)).sqrt() / 2.0 / cost);
                turn = turn.max((a.theta + b.theta).abs() / 2.0);
            }
        }
    }
    // The heuristic divides by both; a degenerate set still needs positive bounds.
    (disp.max(1e-3), turn.max(1e-3))
}
