//! Impact times from the symmetry of free rocking about each θ̇ zero.
//!
//! Between impacts free rocking is conservative and time-reversible, so the stretch
//! between impacts j and j+1 is symmetric about its θ̇ zero m_j: t*_{j+1} = 2m_j − t*_j.
//! Each impact is known to lie in its sample interval [lo, hi] \[s\]; mirrored, a
//! neighbour's interval becomes [2m − hi − w, 2m − lo + w], widened by w = 6σ_m (the
//! zero's standard error), and the intersections, carried forwards and backwards along
//! the record, narrow each impact's interval to a fraction of a sample.

/// A zero of θ̇ (a rotation extremum): its time and standard error \[s\].
#[derive(Debug, Clone, Copy)]
pub struct Zero {
    /// Time of the zero \[s\].
    pub t: f64,
    /// Its standard error \[s\].
    pub sigma: f64,
}

/// Impact times \[s\]: each impact's sample interval `own[j]` (`None`: not found, time
/// NaN) narrowed by its neighbours' intervals mirrored through the θ̇ zeros between
/// (impact j lies between zero j−1 and zero j); the middle of what remains.
pub fn chain_times(own: &[Option<(f64, f64)>], zs: &[Zero]) -> Vec<f64> {
    let n = own.len();
    let mirror = |iv: (f64, f64), z: &Zero| {
        let w = 6.0 * z.sigma;
        (2.0 * z.t - iv.1 - w, 2.0 * z.t - iv.0 + w)
    };
    let meet = |a: (f64, f64), b: Option<(f64, f64)>| match b {
        Some(b) if a.0.max(b.0) <= a.1.min(b.1) => (a.0.max(b.0), a.1.min(b.1)),
        _ => a,
    };
    let mut fwd = own.to_vec();
    for j in 1..n {
        if let (Some(cur), Some(prev)) = (fwd[j], fwd[j - 1]) {
            fwd[j] = Some(meet(cur, Some(mirror(prev, &zs[j - 1]))));
        }
    }
    let mut bwd = own.to_vec();
    for j in (0..n.saturating_sub(1)).rev() {
        if let (Some(cur), Some(next)) = (bwd[j], bwd[j + 1]) {
            bwd[j] = Some(meet(cur, Some(mirror(next, &zs[j]))));
        }
    }
    (0..n)
        .map(|j| match (fwd[j], bwd[j]) {
            (Some(f), b) => {
                let iv = meet(f, b);
                0.5 * (iv.0 + iv.1)
            }
            _ => f64::NAN,
        })
        .collect()
}
