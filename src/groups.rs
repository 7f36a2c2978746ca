//! Groups of outputs: the outputs one pass over a model's state gives together (the plate's
//! tip deflections, its root loads, ...). The co-simulation slave computes a group when one of
//! its outputs is first read and keeps it until the model changes, so reading a few outputs
//! costs what their groups cost ([`crate::slave`]). Each model names its groups
//! ([`crate::plate::model::Outputs::TIPS`], [`crate::spacecraft::SpacecraftOutputs::TIPS`], ...) and
//! fills any set of them (`Plate::outputs_into`, `Spacecraft::outputs_into`).

use std::ops::BitOr;

/// A set of output groups, one bit each (at most 32 a model).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Groups(u32);

impl Groups {
    pub const NONE: Groups = Groups(0);

    /// The group numbered `index` (< 32) alone.
    pub const fn one(index: u32) -> Groups {
        assert!(index < 32, "at most 32 output groups");
        Groups(1 << index)
    }

    /// The groups numbered 0..`n`.
    pub const fn first(n: u32) -> Groups {
        assert!(n <= 32, "at most 32 output groups");
        Groups(if n == 32 { u32::MAX } else { (1 << n) - 1 })
    }

    /// Whether any group of `other` is in the set.
    #[inline]
    pub const fn meets(self, other: Groups) -> bool {
        self.0 & other.0 != 0
    }

    /// The groups of the set that are not in `other`.
    #[inline]
    pub const fn without(self, other: Groups) -> Groups {
        Groups(self.0 & !other.0)
    }

    #[inline]
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }
}

impl BitOr for Groups {
    type Output = Groups;

    #[inline]
    fn bitor(self, other: Groups) -> Groups {
        Groups(self.0 | other.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sets_of_groups() {
        let (a, b) = (Groups::one(0), Groups::one(3));
        let both = a | b;
        assert!(both.meets(a) && both.meets(b) && !a.meets(b));
        assert_eq!(both.without(a), b);
        assert!(both.without(both).is_empty() && !both.is_empty());
        assert_eq!(
            Groups::first(4),
            Groups::one(0) | Groups::one(1) | Groups::one(2) | b
        );
        assert_eq!(
            Groups::first(32).without(Groups::first(31)),
            Groups::one(31)
        );
        assert!(Groups::NONE.is_empty());
    }
}
