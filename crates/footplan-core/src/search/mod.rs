//! Search plumbing shared by the planners, free of any footstep domain: typed node ids, an
//! arena tree with [`Arena::path_to_root`], the node and time [`Budget`], and the
//! [`PlanBuilder`] that turns a search's result into a [`crate::footstep::Plan`].
//!
//! ```
//! use footplan_core::search::{Arena, Linked, NodeId};
//! struct N(Option<NodeId>);
//! impl Linked for N { fn parent(&self) -> Option<NodeId> { self.0 } }
//! let mut a = Arena::new();
//! let root = a.push(N(None));
//! let leaf = a.push(N(Some(root)));
//! assert_eq!(a.path_to_root(leaf).collect::<Vec<_>>(), vec![leaf, root]);
//! ```

mod budget;
mod builder;

use std::num::NonZeroU32;

pub use budget::{Budget, Exhausted, cancel_all};
pub use builder::PlanBuilder;

/// Index of a node in an [`Arena`]; `Option<NodeId>` is as small as a `u32` and says "none"
/// without a sentinel.
///
/// ```
/// use footplan_core::search::NodeId;
/// assert_eq!(NodeId::from_index(7).index(), 7);
/// assert!(NodeId::from_index(1) > NodeId::from_index(0));
/// assert_eq!(std::mem::size_of::<Option<NodeId>>(), 4);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct NodeId(NonZeroU32);

impl NodeId {
    /// The id of the node at `index` (below `u32::MAX`; arenas stop far earlier under any
    /// node budget, and saturate rather than wrap beyond it).
    ///
    /// ```
    /// assert_eq!(footplan_core::search::NodeId::from_index(0).index(), 0);
    /// ```
    pub fn from_index(index: usize) -> Self {
        let v = u32::try_from(index).map_or(u32::MAX, |i| i.saturating_add(1));
        NodeId(NonZeroU32::new(v).unwrap_or(NonZeroU32::MAX))
    }

    /// Position in the arena.
    ///
    /// ```
    /// assert_eq!(footplan_core::search::NodeId::from_index(3).index(), 3);
    /// ```
    pub fn index(self) -> usize {
        (self.0.get() - 1) as usize
    }
}

/// A node that knows its parent.
///
/// ```
/// use footplan_core::search::{Linked, NodeId};
/// struct N(Option<NodeId>);
/// impl Linked for N { fn parent(&self) -> Option<NodeId> { self.0 } }
/// assert!(N(None).parent().is_none());
/// ```
pub trait Linked {
    /// The parent, `None` for a root.
    fn parent(&self) -> Option<NodeId>;
}

/// Nodes in one vector, addressed by [`NodeId`]: growing the tree allocates nothing per node
/// beyond the vector's own growth.
///
/// ```
/// use footplan_core::search::Arena;
/// let mut a: Arena<u8> = Arena::with_capacity(4);
/// let id = a.push(5);
/// assert_eq!(a[id], 5);
/// assert_eq!(a.len(), 1);
/// ```
#[derive(Debug, Clone, Default)]
pub struct Arena<N> {
    nodes: Vec<N>,
}

impl<N> Arena<N> {
    /// An empty arena.
    ///
    /// ```
    /// assert!(footplan_core::search::Arena::<u8>::new().is_empty());
    /// ```
    pub fn new() -> Self {
        Self { nodes: Vec::new() }
    }

    /// An empty arena with room for `n` nodes.
    ///
    /// ```
    /// assert!(footplan_core::search::Arena::<u8>::with_capacity(8).is_empty());
    /// ```
    pub fn with_capacity(n: usize) -> Self {
        Self { nodes: Vec::with_capacity(n) }
    }

    /// Adds a node; returns its id.
    ///
    /// ```
    /// let mut a = footplan_core::search::Arena::new();
    /// assert_eq!(a.push('x').index(), 0);
    /// ```
    pub fn push(&mut self, node: N) -> NodeId {
        self.nodes.push(node);
        NodeId::from_index(self.nodes.len() - 1)
    }

    /// The id the next [`Arena::push`] returns.
    ///
    /// ```
    /// let mut a = footplan_core::search::Arena::new();
    /// let next = a.next_id();
    /// assert_eq!(a.push(1), next);
    /// ```
    pub fn next_id(&self) -> NodeId {
        NodeId::from_index(self.nodes.len())
    }

    /// Number of nodes.
    ///
    /// ```
    /// assert_eq!(footplan_core::search::Arena::<u8>::new().len(), 0);
    /// ```
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when there is no node.
    ///
    /// ```
    /// assert!(footplan_core::search::Arena::<u8>::new().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Removes every node, keeping the allocation.
    ///
    /// ```
    /// let mut a = footplan_core::search::Arena::new();
    /// a.push(1);
    /// a.clear();
    /// assert!(a.is_empty());
    /// ```
    pub fn clear(&mut self) {
        self.nodes.clear();
    }
}

impl<N: Linked> Arena<N> {
    /// `id`, its parent, and so on up to the root.
    ///
    /// ```
    /// use footplan_core::search::{Arena, Linked, NodeId};
    /// struct N(Option<NodeId>);
    /// impl Linked for N { fn parent(&self) -> Option<NodeId> { self.0 } }
    /// let mut a = Arena::new();
    /// let r = a.push(N(None));
    /// assert_eq!(a.path_to_root(r).count(), 1);
    /// ```
    pub fn path_to_root(&self, id: NodeId) -> impl Iterator<Item = NodeId> + '_ {
        // Bounded: parents are pushed before their children, so every step goes to a lower id.
        std::iter::successors(Some(id), |&i| self[i].parent().filter(|&p| p < i))
    }

    /// The ids from the root down to `id`.
    ///
    /// ```
    /// use footplan_core::search::{Arena, Linked, NodeId};
    /// struct N(Option<NodeId>);
    /// impl Linked for N { fn parent(&self) -> Option<NodeId> { self.0 } }
    /// let mut a = Arena::new();
    /// let r = a.push(N(None));
    /// let c = a.push(N(Some(r)));
    /// assert_eq!(a.path_from_root(c), vec![r, c]);
    /// ```
    pub fn path_from_root(&self, id: NodeId) -> Vec<NodeId> {
        let mut ids: Vec<NodeId> = self.path_to_root(id).collect();
        ids.reverse();
        ids
    }
}

impl<N> std::ops::Index<NodeId> for Arena<N> {
    type Output = N;
    fn index(&self, id: NodeId) -> &N {
        &self.nodes[id.index()]
    }
}

impl<N> std::ops::IndexMut<NodeId> for Arena<N> {
    fn index_mut(&mut self, id: NodeId) -> &mut N {
        &mut self.nodes[id.index()]
    }
}
