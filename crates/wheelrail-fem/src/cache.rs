//! A cache of FE contact models per mesh and contact location (issue #11
//! item 4): meshing, factorising and condensing both bodies costs seconds
//! to a minute, the contact solve on the result milliseconds, so a caller
//! that solves one contact location for many loads, or returns to it (a
//! load sweep, the Newton iterations of a curving solution that revisit a
//! lateral shift), builds each model once.
//!
//! The key is everything the model depends on: the contact grid (its
//! origin is the contact location in the patch frame), a description of
//! the bodies (the caller's: e.g. "moas_example1", or the profile pair,
//! side and lateral shift), the mesh and solver options, the materials
//! and the condensation. Two keys equal in every field give the same
//! model; floating-point fields compare exactly (a shift of 1e-15 m is
//! another location).

use crate::material::Isotropic;
use crate::mesh::MeshOptions;
use crate::model::{Condensation, FeContact};
use crate::solve::SolverOptions;
use std::sync::{Arc, Mutex};
use wheelrail_contact::exact::Grid;

/// What an FE contact model depends on.
#[derive(Clone, Debug, PartialEq)]
pub struct CacheKey {
    /// the contact grid
    pub grid: Grid,
    /// the bodies and their placement, as the caller names them
    pub bodies: String,
    /// the mesh options
    pub mesh: MeshOptions,
    /// the solver options
    pub solver: SolverOptions,
    /// the wheel's and the rail's material
    pub materials: (Isotropic, Isotropic),
    /// the condensation
    pub condensation: Condensation,
}

/// Built models by key, shared between threads; at most `capacity` kept
/// (the oldest dropped first: a model of 200k DOF holds ~2 GB of factors).
/// `T` is what is kept of a model: the whole [`FeContact`] (default), or
/// less (the creep model keeps only the condensed compliance,
/// [`crate::creep`]).
#[derive(Debug)]
pub struct FeCache<T = FeContact> {
    capacity: usize,
    entries: Mutex<Vec<(CacheKey, Arc<T>)>>,
}

impl<T> FeCache<T> {
    /// An empty cache keeping at most `capacity` models (at least 1).
    pub fn new(capacity: usize) -> FeCache<T> {
        FeCache {
            capacity: capacity.max(1),
            entries: Mutex::new(Vec::new()),
        }
    }

    /// Number of models held.
    pub fn len(&self) -> usize {
        self.entries.lock().unwrap_or_else(|p| p.into_inner()).len()
    }

    /// True if no model is held.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The model of `key`, built by `build` only if it is not held yet.
    ///
    /// # Errors
    /// `build`'s error (nothing is cached then).
    pub fn get_or_build<E>(&self, key: &CacheKey, build: impl FnOnce() -> Result<T, E>) -> Result<Arc<T>, E> {
        if let Some(hit) = self
            .entries
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, m)| Arc::clone(m))
        {
            return Ok(hit);
        }
        // built outside the lock: another thread may build the same key meanwhile
        let model = Arc::new(build()?);
        let mut entries = self.entries.lock().unwrap_or_else(|p| p.into_inner());
        if let Some((_, m)) = entries.iter().find(|(k, _)| k == key) {
            return Ok(Arc::clone(m));
        }
        if entries.len() == self.capacity {
            entries.remove(0);
        }
        entries.push((key.clone(), Arc::clone(&model)));
        Ok(model)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{CrossedBodies, SemiAxes};

    /// A model is built once per key and again for another grid (another
    /// contact location); the capacity bounds what is held.
    #[test]
    fn builds_once_per_key() {
        let (a, b) = (3.8e-3, 2.7e-3);
        let bodies = CrossedBodies::moas_example1();
        let mesh = MeshOptions {
            half_length: crate::mesh::Size::TimesSemiAxis(3.5),
            ..MeshOptions::default()
        };
        let key = |x0: f64| CacheKey {
            grid: Grid::new(4, 4, x0 - 1.15 * a, x0 + 1.15 * a, -1.15 * b, 1.15 * b).unwrap(),
            bodies: "moas_example1".into(),
            mesh,
            solver: SolverOptions::default(),
            materials: (Isotropic::default(), Isotropic::default()),
            condensation: Condensation::Translated,
        };
        let cache = FeCache::new(1);
        let mut builds = 0;
        let mut build = |k: &CacheKey| {
            builds += 1;
            let mesher = |g: &Grid| bodies.mesh(g, SemiAxes { a, b }, &mesh);
            FeContact::build(
                &k.grid,
                &mesher,
                k.materials,
                k.solver,
                k.condensation,
                &mut |_, _, _| {},
            )
        };
        let k0 = key(0.0);
        let m1 = cache.get_or_build(&k0, || build(&k0)).unwrap();
        let m2 = cache.get_or_build(&k0, || build(&k0)).unwrap();
        assert!(Arc::ptr_eq(&m1, &m2));
        let k1 = key(0.1 * a);
        let m3 = cache.get_or_build(&k1, || build(&k1)).unwrap();
        assert!(!Arc::ptr_eq(&m1, &m3));
        assert_eq!(cache.len(), 1, "capacity 1 keeps the newest only");
        let _ = cache.get_or_build(&k0, || build(&k0)).unwrap();
        assert_eq!(builds, 3, "the first key was dropped by the second and built again");
    }
}
