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
    /// The heuristic at this stance (kept so that a new ε re-keys the open list cheaply).
    pub(super) h: f64,
    pub(super) parent: Option<NodeId>,
    pub(super) state: State,
    /// How the support foot got to its pose (meaningless for roots and terminals).
    pub(super) kind: StepKind,
    /// Terminal nodes: index of their closing steps in `Search::closings`.
    pub(super) extra: Option<u32>,
    /// The pass in which the node was closed (meaningful when `state` is `Closed`): ARA*
    /// empties CLOSED per pass, so a node closed in an earlier pass counts as not closed.
    pub(super) closed_in: u16,
}

impl Linked for Node {
    fn parent(&self) -> Option<NodeId> {
        self.parent
    }
}

/// A state-table entry: the best node of a lattice cell and its cost, so duplicate successors
/// are rejected without touching the node arena. Eight bytes (whether the node is closed is
/// the node's own state): the table is the search's largest random-access structure, and
/// its lookups, not the collision queries, dominate the time per successor.
#[derive(Debug, Clone, Copy)]
pub(super) struct Cell {
    pub(super) idx: NodeId,
    pub(super) g: u32,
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

/// The amortised rate behind the heuristic's distance bound: the smallest `k` with
/// `D(b, a) ≤ k · (c(b) + c(a)) / 2` for every set placement `a` from a stance foot and every
/// set placement `b` that put that foot down, where `D(b, a) = |a − b⁻¹| / 2` is the body
/// centre's move and `c` the least cost of a placement (1, or the enhanced step's for a high
/// step); and `c_root`, the cost to charge the side-by-side start as `b` so that the same
/// inequality holds for the first step. Summed over a walk, the body moves at most
/// `k · (c_last / 2 + C)` for future steps of total cost `C` after a last step of cost
/// `c_last`. Per step the plain bound ([`max_displacement`]) is larger: a straight step after
/// a turning one moves the body farther than one step length, but the turn paid for it.
pub(super) fn amortised_rate(moves: &[Vec<(Pose2, bool)>; 2], w: f64) -> (f64, f64) {
    let cost = |high: bool| if high { f64::from(StepKind::Enhanced.cost()) } else { 1.0 };
    let disp = |a: &Pose2, b: &Pose2| {
        let bi = b.inverse();
        ((a.x - bi.x).powi(2) + (a.y - bi.y).powi(2)).sqrt() / 2.0
    };
    let mut k: f64 = 1e-3;
    for support in [Foot::Left, Foot::Right] {
        for (a, ah) in &moves[support as usize] {
            for (b, bh) in &moves[support.other() as usize] {
                k = k.max(disp(a, b) / ((cost(*ah) + cost(*bh)) / 2.0));
            }
        }
    }
    let mut c_root: f64 = 0.0;
    for support in [Foot::Left, Foot::Right] {
        let beside = Pose2::new(0.0, -support.other().side() * w, 0.0);
        for (a, ah) in &moves[support as usize] {
            c_root = c_root.max(2.0 * disp(a, &beside) / k - cost(*ah));
        }
    }
    (k, c_root)
}
