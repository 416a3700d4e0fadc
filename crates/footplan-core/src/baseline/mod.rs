//! The Kuffner/Chestnutt-style A* footstep planner used as a baseline.
