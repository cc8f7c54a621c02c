//! Whether two specs are one sweep: the same cases in the same order, whatever their
//! comments, layout and line numbers (`rocking sweep --resume`, `rocking merge`).

use super::SweepSpec;

impl SweepSpec {
    /// The spec without what does not make its cases: its name, its text and the lines
    /// of its keys.
    fn cases_only(&self) -> SweepSpec {
        let mut s = self.clone();
        s.source.clear();
        s.text.clear();
        for v in &mut s.vary {
            v.line = 0;
        }
        for b in &mut s.motions {
            b.line = 0;
            if let super::Motions::Records { channels, .. } = &mut b.motions {
                channels.iter_mut().for_each(|c| c.line = 0);
            }
            if let Some(super::VerticalMotion::Records { channels, .. }) = &mut b.vertical {
                channels.iter_mut().for_each(|c| c.line = 0);
            }
        }
        s
    }

    /// Whether `self` and `other`, as parsed, give the same cases: a comment, a blank line
    /// or a number written otherwise (`0.50` for `0.5`, an array for an equal range) is no
    /// change; any value, key, list or block that differs is.
    pub fn same_sweep(&self, other: &SweepSpec) -> bool {
        self.cases_only() == other.cases_only()
    }
}

#[cfg(test)]
mod tests {
    use crate::sweep_spec::parse_spec;
    use std::path::Path;

    const SPEC: &str = "[model]\npreset = \"paper-model\"\n\n[[motion]]\npulse = \"sine\"\n\
        amplitude = { from = 0.1, to = 0.3, count = 3 }\nperiod = 0.5\n";

    fn same(a: &str, b: &str) -> bool {
        let p = |t: &str| parse_spec(t, "s.toml", Path::new(".")).unwrap();
        p(a).same_sweep(&p(b))
    }

    #[test]
    fn comments_and_layout_are_no_change() {
        let commented = format!("# the pulses\n{}", SPEC.replace("period = 0.5", "period = 0.50  # [s]"));
        assert!(same(SPEC, &commented));
        assert!(same(
            SPEC,
            &SPEC.replace("{ from = 0.1, to = 0.3, count = 3 }", "[0.1, 0.2, 0.3]")
        ));
    }

    #[test]
    fn a_value_is_a_change() {
        assert!(!same(SPEC, &SPEC.replace("period = 0.5", "period = 0.6")));
        assert!(!same(SPEC, &SPEC.replace("count = 3", "count = 4")));
        assert!(!same(SPEC, &SPEC.replace("\"sine\"", "\"cosine\"")));
    }
}
