//! A fixed-capacity collection of valid profiles found while solving one DoF.

use crate::profile::Profile;

/// Upper bound on distinct valid profiles kept per DoF; more only arise from numerically duplicated roots.
pub(crate) const CAPACITY: usize = 24;

#[derive(Debug, Clone)]
pub(crate) struct Candidates {
    items: [Profile; CAPACITY],
    len: usize,
}

impl Candidates {
    pub(crate) fn new() -> Candidates {
        Candidates {
            items: [Profile::default(); CAPACITY],
            len: 0,
        }
    }

    pub(crate) fn clear(&mut self) {
        self.len = 0;
    }

    /// Adds a profile unless one of (nearly) the same duration is already present.
    pub(crate) fn push(&mut self, pr: Profile) {
        let d = pr.main_duration();
        for existing in &self.items[..self.len] {
            if (existing.main_duration() - d).abs() <= 1e-12 * d.max(1.0) {
                return;
            }
        }
        if self.len < CAPACITY {
            self.items[self.len] = pr;
            self.len += 1;
        }
    }

    pub(crate) fn as_slice(&self) -> &[Profile] {
        &self.items[..self.len]
    }

    pub(crate) fn len(&self) -> usize {
        self.len
    }

    pub(crate) fn sort_by_duration(&mut self) {
        self.items[..self.len].sort_by(|a, b| a.main_duration().total_cmp(&b.main_duration()));
    }
}
