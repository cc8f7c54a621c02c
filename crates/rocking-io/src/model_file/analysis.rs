//! The `[analysis]` table: the kind of analysis, the rocking law, the restitution, the
//! overturning angle, the time step, gravity and the damping ratios, each optional; and the
//! default kind, which depends on the structure.

use rocking::model::{Analysis, Kind, Law, OverturnAngle, Restitution, Structure};
use toml_edit::{Item, TableLike, Value};

use super::reader::{Entry, Parser};
use super::schema::{RawAnalysis, ANALYSIS_KEYS, DAMPING_EXPECTED, DAMPING_KEYS, DT, GRAVITY, RESTITUTION_EXPECTED};
use super::ModelFileError;

impl<'a> Parser<'a> {
    /// The options of the `[analysis]` table, the defaults where a key is absent.
    pub(super) fn analysis(&mut self, table: &'a dyn TableLike) -> Result<RawAnalysis, ModelFileError> {
        let mut a = RawAnalysis::default();
        for e in self.entries("analysis", table) {
            match e.name {
                "kind" => a.kind = Some(self.named(&e, &Kind::ALL, Kind::name)?),
                "law" => a.law = self.named(&e, &Law::ALL, Law::name)?,
                "overturn_angle" => a.overturn_angle = self.named(&e, &OverturnAngle::ALL, OverturnAngle::name)?,
                "restitution" => a.restitution = self.restitution(&e)?,
                "dt" => a.dt = Some(self.number(&e, &DT.expected())?),
                "gravity" => a.gravity = self.number(&e, &GRAVITY.expected())?,
                "damping" => self.damping(&e, &mut a)?,
                _ => return Err(self.unknown(&e, &ANALYSIS_KEYS)),
            }
        }
        Ok(a)
    }

    /// `restitution = "momentum"`, `"paper"` or a number.
    fn restitution(&self, e: &Entry) -> Result<Restitution, ModelFileError> {
        match e.item {
            Item::Value(Value::String(s)) => Restitution::named(s.value())
                .map_err(|_| self.err_at(e, format!("{}: expected {RESTITUTION_EXPECTED}", self.shown(e)))),
            _ => {
                let v = self.number(e, RESTITUTION_EXPECTED)?;
                Restitution::value(v).map_err(|err| self.model_error(err))
            }
        }
    }

    /// The damping table (inline or `[analysis.damping]`), into `a.damping`.
    fn damping(&mut self, e: &Entry<'a>, a: &mut RawAnalysis) -> Result<(), ModelFileError> {
        let expected = format!("a table of damping ratios {{ {} }}", DAMPING_KEYS.join(", "));
        let t = self.table(e, &expected)?;
        for d in self.entries("analysis.damping", t) {
            let slot = match d.name {
                "sticking_horizontal" => &mut a.damping.sticking_horizontal,
                "sticking_vertical" => &mut a.damping.sticking_vertical,
                "rocking_axial" => &mut a.damping.rocking_axial,
                _ => return Err(self.unknown(&d, &DAMPING_KEYS)),
            };
            *slot = self.number(&d, DAMPING_EXPECTED)?;
        }
        Ok(())
    }
}

impl RawAnalysis {
    /// The analysis of `structure`: without `kind` in the file, `"flexible"` for an A-frame
    /// with a column stiffness and `"rigid"` otherwise; without `dt`, `Analysis::default().dt`.
    pub(super) fn resolve(&self, structure: &Structure) -> Analysis {
        let stiff = match structure {
            Structure::AFrame(f) => f.column_stiffness.is_some(),
            Structure::Block(_) => false,
        };
        let kind = self.kind.unwrap_or(if stiff { Kind::Flexible } else { Kind::Rigid });
        Analysis {
            kind,
            law: self.law,
            restitution: self.restitution,
            overturn_angle: self.overturn_angle,
            dt: self.dt.unwrap_or(Analysis::default().dt),
            damping: self.damping,
        }
    }
}
