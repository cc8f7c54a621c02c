//! `rocking fragility` on a results.csv whose answer is known by hand, and on a real
//! record suite.

mod common;

use common::*;
use std::fs;
use std::path::Path;

/// The hand-computed case of `rocking/tests/fragility.rs` through the binary: at 0.2 g
/// 1 of 4 cases reach θ/θcr = 0.25, at 0.8 g 3 of 4 (one of them overturned, which
/// exceeds every limit). The fit is θ = 0.4 g, β = ln 2/Φ⁻¹(3/4) = 1.0276646. An error row
/// is left out; the overturned limit (0 of 4, then 1 of 4) is mixed at 0.8 g only: no fit.
#[test]
fn the_hand_computed_case_through_the_binary() {
    let dir = out_dir("fragility-hand");
    fs::create_dir_all(&dir).unwrap();
    let rows = "case,kind,pga_g,outcome,theta_over_theta_cr,message\n\
        0,rigid,0.2,at_rest,0.3,\n1,rigid,0.2,at_rest,0.1,\n2,rigid,0.2,at_rest,0.1,\n3,rigid,0.2,at_rest,0.1,\n\
        4,rigid,0.8,at_rest,0.3,\n5,rigid,0.8,at_rest,0.4,\n6,rigid,0.8,overturned,,\n7,rigid,0.8,at_rest,0.1,\n\
        8,rigid,0.8,error,,\"non-finite, at t = 1 s\"\n";
    fs::write(dir.join("results.csv"), rows).unwrap();
    let d = dir.to_str().unwrap();
    let o = rocking_ok(&[
        "fragility",
        d,
        "--im",
        "pga_g",
        "--edp",
        "theta_over_theta_cr",
        "--limits",
        "0.25,overturned",
    ]);
    assert!(
        stderr(&o).contains("1 cases with outcome = error left out"),
        "{}",
        stderr(&o)
    );
    let (h, fits) = csv(&dir.join("fragility-fit.csv"));
    assert_eq!(
        h.join(","),
        "limit,median,beta,se_ln_median,se_beta,levels,cases,log_likelihood"
    );
    assert_eq!(fits[0][0], "0.25");
    let (m, b): (f64, f64) = (fits[0][1].parse().unwrap(), fits[0][2].parse().unwrap());
    assert!(
        (m - 0.4).abs() < 1e-9 && (b - 2f64.ln() / 0.6744897501960817).abs() < 1e-9,
        "{fits:?}"
    );
    assert_eq!(fits[1][..3], ["overturned", "", ""]);
    assert!(String::from_utf8_lossy(&o.stdout)
        .contains("mixed at one level only (1 of 4 at pga_g = 0.8; none of the 4 below it)"));
    let (_, table) = csv(&dir.join("fragility.csv"));
    assert_eq!(table[0][..5], ["0.25", "0.2", "4", "1", "0.25"]);
    assert_eq!(table[1][..5], ["0.25", "0.8", "4", "3", "0.75"]);
    // A column that is not there, a limit that is not a number.
    let o = rocking(&[
        "fragility",
        d,
        "--im",
        "pga",
        "--edp",
        "theta_over_theta_cr",
        "--limits",
        "0.25",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no column `pga`"), "{}", stderr(&o));
    let o = rocking(&[
        "fragility",
        d,
        "--im",
        "pga_g",
        "--edp",
        "theta_over_theta_cr",
        "--limits",
        "big",
    ]);
    assert_eq!(o.status.code(), Some(2));
}

/// A sweep over the recorded suite (every horizontal record of ROCKING_RECORDS_DIR,
/// copied to a folder of its own without the vertical BNZ channel, which a sweep refuses)
/// at PGA levels, the rigid pier, then its fragility: the median of a higher limit state
/// is higher.
#[test]
#[ignore = "needs ROCKING_RECORDS_DIR"]
fn a_record_suite_sweep_and_its_fragility() {
    let records = std::env::var("ROCKING_RECORDS_DIR").expect("ROCKING_RECORDS_DIR");
    let dir = out_dir("fragility-suite");
    let suite = dir.join("horizontal");
    fs::create_dir_all(&suite).unwrap();
    for e in fs::read_dir(&records).unwrap() {
        let name = e.unwrap().file_name().into_string().unwrap();
        if name != "README.md" && !name.contains(".BNZ.") {
            fs::copy(Path::new(&records).join(&name), suite.join(&name)).unwrap();
        }
    }
    let spec = format!(
        "[model]\npreset = \"paper-model\"\nkinds = [\"rigid\"]\n[[motion]]\nrecords_dir = \"{}\"\n\
         time_scale = 0.125\npga = {{ from = 0.1, to = 1.5, count = 15 }}\n",
        suite.display()
    );
    fs::write(dir.join("suite.toml"), spec).unwrap();
    let out = dir.join("ida");
    let o = rocking(&[
        "sweep",
        dir.join("suite.toml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.code() == Some(0), "{}", stderr(&o));
    rocking_ok(&[
        "fragility",
        out.to_str().unwrap(),
        "--im",
        "pga_g",
        "--edp",
        "theta_over_theta_cr",
        "--limits",
        "0.1,0.5",
    ]);
    let (_, fits) = csv(&out.join("fragility-fit.csv"));
    let m: Vec<f64> = fits.iter().map(|r| r[1].parse().unwrap()).collect();
    assert!(m[0] < m[1], "{fits:?}");
}
