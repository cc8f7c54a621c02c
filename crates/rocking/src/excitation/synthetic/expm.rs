//! The exponential of a 4×4 matrix by scaling and squaring of a Taylor polynomial: enough for
//! the filter maps, whose matrices are small and well scaled (‖MΔt‖₁ ≈ ωΔt).

pub(super) type M4 = [[f64; 4]; 4];

fn mul4(a: &M4, b: &M4) -> M4 {
    let mut r = [[0.0; 4]; 4];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, rij) in row.iter_mut().enumerate() {
            *rij = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j];
        }
    }
    r
}

/// exp(m) by scaling by 2^−s until the 1-norm is ≤ 1/4, a Taylor polynomial of degree 14
/// (truncation < 1e-20 relative) and s squarings.
pub(super) fn expm4(m: &M4) -> M4 {
    let norm = (0..4)
        .map(|j| (0..4).map(|i| m[i][j].abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let mut s = 0;
    let mut scale = 1.0;
    while norm * scale > 0.25 {
        scale *= 0.5;
        s += 1;
    }
    let a = m.map(|row| row.map(|x| x * scale));
    let id: M4 = std::array::from_fn(|i| std::array::from_fn(|j| if i == j { 1.0 } else { 0.0 }));
    // Horner: p = I + a/1 (I + a/2 (I + … (I + a/14))).
    let mut p = id;
    for k in (1..=14).rev() {
        let ap = mul4(&a, &p);
        let kf = k as f64;
        p = std::array::from_fn(|i| std::array::from_fn(|j| id[i][j] + ap[i][j] / kf));
    }
    for _ in 0..s {
        p = mul4(&p, &p);
    }
    p
}
