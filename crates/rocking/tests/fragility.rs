//! The lognormal fragility fit (Baker 2015) against a hand-computed case and against data
//! drawn from a known lognormal.

use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rocking::analysis::fragility::{fit, normal_cdf, Level};

/// Two levels, 1 of 4 exceeding at 0.2 and 3 of 4 at 0.8: the two-parameter model is
/// saturated, so the maximum likelihood fits both fractions exactly,
/// Φ((ln 0.2 − ln θ)/β) = 1/4 and Φ((ln 0.8 − ln θ)/β) = 3/4. By symmetry
/// ln θ = (ln 0.2 + ln 0.8)/2, θ = 0.4, and β = (ln 0.8 − ln 0.4)/Φ⁻¹(3/4)
/// = ln 2 / 0.6744897501960817 = 1.0276646...
#[test]
fn a_hand_computed_case() {
    let levels = [
        Level {
            im: 0.2,
            count: 4,
            exceeded: 1,
        },
        Level {
            im: 0.8,
            count: 4,
            exceeded: 3,
        },
    ];
    let f = fit(&levels).unwrap();
    let beta = 2f64.ln() / 0.6744897501960817;
    assert!((f.median - 0.4).abs() < 1e-10, "{f:?}");
    assert!((f.beta - beta).abs() < 1e-10, "{f:?} against β = {beta}");
    assert!((f.probability(0.2) - 0.25).abs() < 1e-10);
    // ln L = 2·[ln(1/4) + 3 ln(3/4)] at the saturated fit.
    let ll = 2.0 * (0.25f64.ln() + 3.0 * 0.75f64.ln());
    assert!(
        (f.log_likelihood - ll).abs() < 1e-10,
        "{} against {ll}",
        f.log_likelihood
    );
}

/// Exceedances drawn from a known lognormal fragility (θ = 0.4 g, β = 0.35) at 10
/// intensity levels, 100 analyses each. Over 400 such data sets, the fitted median and β
/// fall within one of their standard errors of the truth about 68 % of the time (a
/// normal estimator: 68.3 %), and within three nearly always: the estimates are unbiased
/// and their standard errors right.
#[test]
fn synthetic_data_from_a_known_lognormal() {
    let (theta, beta): (f64, f64) = (0.4, 0.35);
    let ims: Vec<f64> = (1..=10).map(|i| 0.1 * i as f64).collect();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut uniform = move || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    let sets = 400;
    let (mut within_median, mut within_beta, mut outside_3) = (0, 0, 0);
    for _ in 0..sets {
        let levels: Vec<Level> = ims
            .iter()
            .map(|&im| {
                let p = normal_cdf((im / theta).ln() / beta);
                let exceeded = (0..100).filter(|_| uniform() < p).count() as u64;
                Level {
                    im,
                    count: 100,
                    exceeded,
                }
            })
            .collect();
        let f = fit(&levels).unwrap();
        let zm = (f.median.ln() - theta.ln()) / f.se_ln_median;
        let zb = (f.beta - beta) / f.se_beta;
        within_median += usize::from(zm.abs() < 1.0);
        within_beta += usize::from(zb.abs() < 1.0);
        outside_3 += usize::from(zm.abs() > 3.0 || zb.abs() > 3.0);
    }
    let (fm, fb) = (within_median as f64 / sets as f64, within_beta as f64 / sets as f64);
    eprintln!("within one standard error: median {fm}, beta {fb}; beyond three: {outside_3}");
    // 400 sets: the binomial sampling error of a 68 % fraction is 2.3 %; allow 3 of them.
    assert!((fm - 0.683).abs() < 0.07, "median within 1 SE in {fm} of the sets");
    assert!((fb - 0.683).abs() < 0.07, "beta within 1 SE in {fb} of the sets");
    assert!(outside_3 <= 8, "{outside_3} of {sets} sets beyond 3 SE");
}
