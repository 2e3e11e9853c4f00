//! The run: the world and its step, which moves the discs through the stages in order, and
//! the one simulation loop that reports its frames.

pub mod simulate;
pub mod world;
