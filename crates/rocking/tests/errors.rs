//! Errors as kinds with fields: each rule of `System::new` that refuses a combination of
//! options names the option (with its model-file key), its value and the structure, so
//! that a caller can say it at its own place. The rules are those documented on
//! `System::new` and in the README's model-file section.

use rocking::dynamics::System;
use rocking::error::{ErrorKind, Shape};
use rocking::model::{AFrame, Analysis, Block, Kind, Law, Restitution, Structure};
use rocking::{ModelError, SimError};

fn block() -> Structure {
    Structure::Block(Block::new(1000.0, 0.2, 1.0).unwrap())
}

/// The paper's Table I model without a column stiffness: a rigid frame.
fn rigid_frame() -> Structure {
    Structure::AFrame(AFrame::new(2.0, 0.2, 1.789e4, 171.2).unwrap())
}

fn refused(s: &Structure, a: Analysis) -> ModelError {
    match System::new(s, &a) {
        Ok(_) => panic!("accepted {a:?}"),
        Err(e) => e,
    }
}

#[test]
fn a_block_is_analysed_rigid_only() {
    let a = Analysis {
        kind: Kind::Flexible,
        ..Analysis::default()
    };
    match refused(&block(), a) {
        ModelError::OnlyValue {
            option, value, given, ..
        } => {
            assert_eq!(option.key().as_deref(), Some("analysis.kind"));
            assert_eq!((value, given), ("flexible", Shape::Block));
        }
        e => panic!("{e}"),
    }
}

#[test]
fn an_elastic_kind_needs_the_column_stiffness() {
    let a = Analysis {
        kind: Kind::Fixed,
        ..Analysis::default()
    };
    match refused(&rigid_frame(), a) {
        ModelError::Needs {
            option, value, give, ..
        } => {
            assert_eq!(option.key().as_deref(), Some("analysis.kind"));
            assert_eq!(value, "fixed");
            let keys: Vec<Vec<String>> = give
                .iter()
                .map(|set| set.iter().map(|p| p.key().unwrap()).collect())
                .collect();
            assert_eq!(
                keys,
                [
                    vec!["structure.column_stiffness"],
                    vec!["structure.youngs_modulus", "structure.column_area"]
                ]
            );
        }
        e => panic!("{e}"),
    }
}

#[test]
fn housner_is_for_blocks_and_paper_restitution_for_a_frames() {
    let housner = Analysis {
        kind: Kind::Rigid,
        law: Law::Housner,
        ..Analysis::default()
    };
    let e = refused(&rigid_frame(), housner);
    assert!(
        matches!(e, ModelError::NotApplicable { option, value: "housner", given: Shape::AFrame, .. } if option.name == "law"),
        "{e}"
    );
    let paper = Analysis {
        kind: Kind::Rigid,
        restitution: Restitution::Paper,
        ..Analysis::default()
    };
    let e = refused(&block(), paper);
    assert!(
        matches!(e, ModelError::NotApplicable { option, value: "paper", given: Shape::Block, .. } if option.name == "restitution"),
        "{e}"
    );
}

#[test]
fn out_of_range_carries_its_table_and_bad_input_is_its_kind() {
    let e = AFrame::new(-2.0, 0.2, 1.789e4, 171.2).unwrap_err();
    match &e {
        ModelError::OutOfRange { parameter, value, .. } => {
            assert_eq!(parameter.key().as_deref(), Some("structure.height"));
            assert_eq!(*value, -2.0);
        }
        e => panic!("{e}"),
    }
    assert_eq!(e.kind(), ErrorKind::Input);
    assert_eq!(SimError::from(e).kind(), ErrorKind::Input);
    let failed = SimError::NonFinite { t: 1.0, phase: "stick" };
    assert_eq!(failed.kind(), ErrorKind::Computation);
}
