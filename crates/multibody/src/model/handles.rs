//! Typed handles: indices that cannot be mixed up between element kinds.

use serde::{Deserialize, Serialize};

macro_rules! handle {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
        pub struct $name(pub(crate) usize);
        impl $name {
            /// The element's position in its model list.
            pub fn index(self) -> usize {
                self.0
            }
        }
    };
}

handle!(
    /// A rigid body, or the ground ([`BodyId::GROUND`]).
    BodyId
);
handle!(
    /// A frame fixed on a body.
    MarkerId
);
handle!(
    /// A joint between two markers (or a gear pair).
    JointId
);
handle!(
    /// A driver prescribing a joint coordinate.
    DriverId
);
handle!(
    /// An applied force element.
    ForceId
);

impl BodyId {
    /// The ground: fixed, infinitely massive, pose identity.
    pub const GROUND: BodyId = BodyId(usize::MAX);

    /// `true` for the ground.
    pub fn is_ground(self) -> bool {
        self == Self::GROUND
    }

    /// The index of a moving body, `None` for the ground.
    pub fn moving(self) -> Option<usize> {
        if self.is_ground() {
            None
        } else {
            Some(self.0)
        }
    }
}
