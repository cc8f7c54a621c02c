//! Dimensions in the base (M, L, T) and Buckingham's Π theorem (Buckingham 1914; Langhaar,
//! *Dimensional Analysis and Theory of Models*, 1951, ch. 3).
//!
//! The dimensional matrix D has one column per variable and one row per base dimension
//! (M, L, T); its entries are the exponents. With rank r = 3, n variables form n − 3
//! independent dimensionless groups Π, a basis of the null space of D. Choosing three
//! repeating variables with an invertible 3×3 block D_r (here h, g and E), the basis
//! vector of every other variable q is (−D_r⁻¹ d_q on the repeating ones, 1 on q):
//! Π_q = q / (h^x₁ g^x₂ E^x₃) with D_r x = d_q. Model and prototype are similar when every
//! Π has the same value in both; so q_model/q_prototype = λ_h^x₁ λ_g^x₂ λ_E^x₃.

use nalgebra::{Matrix3, Vector3};

/// Exponents of mass, length and time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dim {
    /// Exponent of mass M.
    pub m: f64,
    /// Exponent of length L.
    pub l: f64,
    /// Exponent of time T.
    pub t: f64,
}

impl Dim {
    /// A dimension M^m L^l T^t.
    pub const fn new(m: f64, l: f64, t: f64) -> Self {
        Dim { m, l, t }
    }
    fn vector(self) -> Vector3<f64> {
        Vector3::new(self.m, self.l, self.t)
    }
    /// Length \[m\].
    pub const LENGTH: Dim = Dim::new(0.0, 1.0, 0.0);
    /// Time \[s\].
    pub const TIME: Dim = Dim::new(0.0, 0.0, 1.0);
    /// Mass \[kg\].
    pub const MASS: Dim = Dim::new(1.0, 0.0, 0.0);
    /// Frequency \[Hz\].
    pub const FREQUENCY: Dim = Dim::new(0.0, 0.0, -1.0);
    /// Velocity \[m/s\].
    pub const VELOCITY: Dim = Dim::new(0.0, 1.0, -1.0);
    /// Acceleration \[m/s²\].
    pub const ACCELERATION: Dim = Dim::new(0.0, 1.0, -2.0);
    /// Force \[N\].
    pub const FORCE: Dim = Dim::new(1.0, 1.0, -2.0);
    /// Stiffness \[N/m\].
    pub const STIFFNESS: Dim = Dim::new(1.0, 0.0, -2.0);
    /// Stress \[Pa\].
    pub const STRESS: Dim = Dim::new(1.0, -1.0, -2.0);
    /// Density \[kg/m³\].
    pub const DENSITY: Dim = Dim::new(1.0, -3.0, 0.0);
    /// Area \[m²\].
    pub const AREA: Dim = Dim::new(0.0, 2.0, 0.0);
}

/// A variable of the pier problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    /// Its symbol.
    pub symbol: &'static str,
    /// What it is.
    pub name: &'static str,
    /// Its dimension.
    pub dim: Dim,
}

/// The governing variables of the A-frame pier; the first three (h, g, E) repeat.
pub const VARIABLES: [Variable; 11] = [
    Variable {
        symbol: "h",
        name: "height",
        dim: Dim::LENGTH,
    },
    Variable {
        symbol: "g",
        name: "gravity",
        dim: Dim::ACCELERATION,
    },
    Variable {
        symbol: "E",
        name: "Young's modulus",
        dim: Dim::STRESS,
    },
    Variable {
        symbol: "b",
        name: "half-width",
        dim: Dim::LENGTH,
    },
    Variable {
        symbol: "W",
        name: "deck weight",
        dim: Dim::FORCE,
    },
    Variable {
        symbol: "P",
        name: "column weight",
        dim: Dim::FORCE,
    },
    Variable {
        symbol: "k",
        name: "column stiffness EA/R",
        dim: Dim::STIFFNESS,
    },
    Variable {
        symbol: "A",
        name: "column area",
        dim: Dim::AREA,
    },
    Variable {
        symbol: "rho",
        name: "density",
        dim: Dim::DENSITY,
    },
    Variable {
        symbol: "t",
        name: "time",
        dim: Dim::TIME,
    },
    Variable {
        symbol: "a_g",
        name: "ground acceleration",
        dim: Dim::ACCELERATION,
    },
];

/// The dimensional matrix D (3 × n): rows M, L, T; one column per variable.
pub fn dimensional_matrix(vars: &[Variable]) -> nalgebra::DMatrix<f64> {
    nalgebra::DMatrix::from_fn(3, vars.len(), |r, c| vars[c].dim.vector()[r])
}

/// A dimensionless group Π = q / (h^x₁ g^x₂ E^x₃).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PiGroup {
    /// The variable q.
    pub variable: Variable,
    /// The exponents (x₁, x₂, x₃) of the repeating variables (h, g, E).
    pub exponents: [f64; 3],
}

/// Exponents x of the repeating variables with D_r x = d: the scale of a quantity of
/// dimension `d` is λ_h^x₁ λ_g^x₂ λ_E^x₃.
pub fn repeating_exponents(d: Dim) -> [f64; 3] {
    let dr = Matrix3::from_columns(&[
        VARIABLES[0].dim.vector(),
        VARIABLES[1].dim.vector(),
        VARIABLES[2].dim.vector(),
    ]);
    let x = dr
        .lu()
        .solve(&d.vector())
        .expect("h, g and E are dimensionally independent");
    [x[0] + 0.0, x[1] + 0.0, x[2] + 0.0]
}

/// The n − 3 Π groups of [`VARIABLES`]: a basis of the null space of the dimensional matrix.
pub fn pi_groups() -> Vec<PiGroup> {
    VARIABLES[3..]
        .iter()
        .map(|&v| PiGroup {
            variable: v,
            exponents: repeating_exponents(v.dim),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_group_is_in_the_null_space_and_the_rank_is_three() {
        let d = dimensional_matrix(&VARIABLES);
        assert_eq!(d.rank(1e-12), 3);
        for g in pi_groups() {
            // The null-space vector: −x on (h, g, E), 1 on the variable.
            let mut v = nalgebra::DVector::zeros(VARIABLES.len());
            let i = VARIABLES.iter().position(|w| w.symbol == g.variable.symbol).unwrap();
            v[i] = 1.0;
            for k in 0..3 {
                v[k] -= g.exponents[k];
            }
            assert!((&d * v).norm() < 1e-14, "{}", g.variable.symbol);
        }
        // Force: F/(E h²) is dimensionless, so x = (2, 0, 1).
        let x = repeating_exponents(Dim::FORCE);
        assert!((x[0] - 2.0).abs() < 1e-14 && x[1].abs() < 1e-14 && (x[2] - 1.0).abs() < 1e-14);
    }
}
