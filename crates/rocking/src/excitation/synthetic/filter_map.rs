//! The exact one-step map of a second-order filter s̈ + 2ζωṡ + ω²s = f(t) over Δt, for an
//! input constant or linear over the step, from one 4×4 matrix exponential (Van Loan 1978).

use super::expm::expm4;

/// The exact one-step map of s̈ + 2ζωṡ + ω²s = f(t) over Δt, state (s, ṡ):
/// x_{j+1} = Φ x_j + Γ₀ f_j + Γ₁ (f_{j+1} − f_j), exact for f linear over the step
/// (Γ₁ unused for f constant), and the output row c = (ω², 2ζω).
pub(super) struct Filter {
    pub(super) phi: [[f64; 2]; 2],
    pub(super) gamma0: [f64; 2],
    pub(super) gamma1: [f64; 2],
    pub(super) c: [f64; 2],
}

impl Filter {
    pub(super) fn new(omega: f64, zeta: f64, dt: f64) -> Self {
        // Van Loan: with M = [[A, B, 0], [0, 0, 1/Δt], [0, 0, 0]], exp(MΔt) holds Φ = e^{AΔt},
        // Γ₀ = ∫₀^Δt e^{A(Δt−τ)} B dτ and Γ₁ = ∫₀^Δt e^{A(Δt−τ)} B τ/Δt dτ.
        let w2 = omega * omega;
        let c = 2.0 * zeta * omega;
        let m = [
            [0.0, dt, 0.0, 0.0],
            [-w2 * dt, -c * dt, dt, 0.0],
            [0.0, 0.0, 0.0, 1.0],
            [0.0, 0.0, 0.0, 0.0],
        ];
        let e = expm4(&m);
        Filter {
            phi: [[e[0][0], e[0][1]], [e[1][0], e[1][1]]],
            gamma0: [e[0][2], e[1][2]],
            gamma1: [e[0][3], e[1][3]],
            c: [w2, c],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn filter_maps_match_the_closed_form() {
        // Under-damped closed form of e^{AΔt}, Γ₀ = A⁻¹(Φ − I)B and Γ₁ = A⁻¹(Γ₀/Δt − B);
        // the Taylor-and-squaring exponential agrees to rounding (1e-13 relative).
        let (w, z, dt) = (15.0_f64, 0.6_f64, 0.005_f64);
        let f = Filter::new(w, z, dt);
        let wd = w * (1.0 - z * z).sqrt();
        let (ex, c, s) = ((-z * w * dt).exp(), (wd * dt).cos(), (wd * dt).sin());
        let phi = [
            [ex * (c + z * w / wd * s), ex * s / wd],
            [-ex * w * w * s / wd, ex * (c - z * w / wd * s)],
        ];
        // A⁻¹ = [[−2ζ/ω, −1/ω²], [1, 0]].
        let ainv = |v: [f64; 2]| [-2.0 * z / w * v[0] - v[1] / (w * w), v[0]];
        let g0 = ainv([phi[0][1], phi[1][1] - 1.0]);
        let g1 = ainv([g0[0] / dt, g0[1] / dt - 1.0]);
        // Γ₁'s closed form subtracts Γ₀/Δt − B, which is O(ωΔt) of B: it loses about three
        // digits, hence 1e-11 for Γ₁ (an exact rational Taylor sum agrees with the matrix
        // exponential's Γ₁[0] = 4.073441941012256e-6 to 1 ulp).
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-13 * b.abs().max(1e-300);
        let close1 = |a: f64, b: f64| (a - b).abs() <= 1e-11 * b.abs().max(1e-300);
        for (i, row) in phi.iter().enumerate() {
            for (j, pij) in row.iter().enumerate() {
                assert!(close(f.phi[i][j], *pij), "phi[{i}][{j}]");
            }
            assert!(close(f.gamma0[i], g0[i]), "gamma0[{i}]: {} vs {}", f.gamma0[i], g0[i]);
            assert!(close1(f.gamma1[i], g1[i]), "gamma1[{i}]: {} vs {}", f.gamma1[i], g1[i]);
        }
    }
}
