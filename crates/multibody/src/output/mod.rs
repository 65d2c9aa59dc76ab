//! What the user reads: reactions in frames, driver efforts, relative motion.

pub mod history;
pub mod reaction;
pub mod relative;

pub use history::{Sample, TimeHistory};
pub use reaction::{
    driver_effort, gear_tooth_force, joint_multipliers, joint_reaction, Frame, JointReaction,
};
pub use relative::{relative_motion, RelativeMotion};
