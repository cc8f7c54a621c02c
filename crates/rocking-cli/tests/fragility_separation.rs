//! `rocking fragility` on data without a lognormal fit: what it says is the data's real
//! shape (mixed at one level only, or perfectly separated), with the intensity named.

mod common;

use common::*;
use std::fmt::Write as _;
use std::fs;

/// A results.csv of 14 records at each of `levels` (pga_g, how many of the 14 reach
/// θ/θcr = 1).
fn suite(name: &str, levels: &[(f64, usize)]) -> std::path::PathBuf {
    let dir = out_dir(name);
    fs::create_dir_all(&dir).unwrap();
    let mut rows = String::from("case,kind,pga_g,outcome,theta_over_theta_cr\n");
    let mut case = 0;
    for &(pga, exceeding) in levels {
        for record in 0..14 {
            let demand = if record < exceeding { 1.5 } else { 0.5 };
            writeln!(rows, "{case},rigid,{pga},at_rest,{demand}").unwrap();
            case += 1;
        }
    }
    fs::write(dir.join("results.csv"), rows).unwrap();
    dir
}

fn no_fit(dir: &std::path::Path) -> String {
    let o = rocking_ok(&[
        "fragility",
        dir.to_str().unwrap(),
        "--im",
        "pga_g",
        "--edp",
        "theta_over_theta_cr",
        "--limits",
        "1",
    ]);
    let (_, fits) = csv(&dir.join("fragility-fit.csv"));
    assert_eq!(fits[0][..3], ["1", "", ""], "no median, no β");
    stdout(&o)
        .lines()
        .find(|l| l.contains("no fit"))
        .unwrap_or_default()
        .to_string()
}

/// None of 14 exceed at 0.1 g, 12 of 14 at 0.2 g, all 14 at 0.3 g: not separated by
/// intensity (0.2 g holds both outcomes), but the likelihood's supremum is at β → 0 with
/// the median at 0.2 g: the levels below and above are then fitted exactly and 0.2 g alone
/// by Φ(u) = 12/14 at u = (ln 0.2 − ln θ)/β, θ → 0.2 as β → 0 (Albert & Anderson 1984,
/// quasi-complete separation).
#[test]
fn mixed_at_one_level_only_is_said_so() {
    let dir = suite("fragility-mixed-one-level", &[(0.1, 0), (0.2, 12), (0.3, 14)]);
    let line = no_fit(&dir);
    assert!(
        line.contains(
            "the exceedances are mixed at one level only (12 of 14 at pga_g = 0.2; none of the 14 below it, all 14 \
             above it): beta -> 0 with the median at 0.2"
        ),
        "{line}"
    );
    assert!(
        line.contains("add levels around it") && !line.contains("perfectly separated"),
        "{line}"
    );
}

/// None at 0.1 g, all at 0.2 g: perfectly separated, β → 0 with the median anywhere
/// between the two levels.
#[test]
fn perfect_separation_names_the_gap() {
    let dir = suite("fragility-separated", &[(0.1, 0), (0.2, 14)]);
    let line = no_fit(&dir);
    assert!(
        line.contains("perfectly separated by intensity (none up to pga_g = 0.1, all from 0.2)"),
        "{line}"
    );
    assert!(line.contains("add intensity levels between 0.1 and 0.2"), "{line}");
}

/// One safe record above the mixed level is enough for a finite maximum: a fit, with the
/// median between 0.1 and 0.3 g.
#[test]
fn one_safe_record_above_gives_a_fit() {
    let dir = suite("fragility-mixed-two-levels", &[(0.1, 0), (0.2, 12), (0.3, 13)]);
    rocking_ok(&[
        "fragility",
        dir.to_str().unwrap(),
        "--im",
        "pga_g",
        "--edp",
        "theta_over_theta_cr",
        "--limits",
        "1",
    ]);
    let (_, fits) = csv(&dir.join("fragility-fit.csv"));
    let median: f64 = fits[0][1].parse().unwrap();
    assert!(median > 0.1 && median < 0.3, "{fits:?}");
}
