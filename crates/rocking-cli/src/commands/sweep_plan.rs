//! Everything a sweep needs before its first case: the spec, the model of every variant
//! compiled, every record read and played in time, a hash of every input. Bad input is
//! found here, before any case runs.
//!
//! Each case runs at the time step `rocking simulate` takes for it: the model file's
//! `analysis.dt` or a `[vary] dt` when given (checked, as simulate checks it, against every
//! motion of the sweep before the first case), else the automatic step of its variant
//! under its motion (`rocking::analysis::timestep`), the variant compiled once and set to
//! that step for each case.

use super::sweep_channels::{check_named, ChannelTaken, Read};
use crate::error::bad;
use crate::timestep::{self, Given, Source, Step};
use anyhow::{Context, Result};
use rocking::analysis::observer::WithReactions;
use rocking::analysis::timestep::{auto_dt, ExcitationScales};
use rocking::analysis::{simulate, Initial, NoHistory, Summary};
use rocking::dynamics::System;
use rocking::excitation::synthetic::{Synthetic, DEFAULT_DT as SYNTHETIC_DT};
use rocking::excitation::{GroundMotion, Harmonic, Pulse, Record, WithVertical};
use rocking::model::Kind;
use rocking::units::{from_g, to_g};
use rocking_io::model_file::parse_model;
use rocking_io::presets;
use rocking_io::records::{read_bytes, ReadOptions};
use rocking_io::sweep_model::{check_keys, variant};
use rocking_io::sweep_results::{row, sha256_hex, Played};
use rocking_io::sweep_spec::{
    parse_spec, Case, CaseMotion, ModelSource, Motions, NamedChannel, RecordFile, SweepSpec, VerticalMotion,
};
use std::borrow::Cow;
use std::fs;
use std::path::{Path, PathBuf};

/// A sweep ready to run.
pub struct Plan {
    /// The spec, with its kinds and record folders filled in.
    pub spec: SweepSpec,
    /// The model of every variant ([`SweepSpec::variant`]).
    pub variants: Variants,
    /// Per motion block, its records played in time (empty for other blocks).
    pub records: Vec<Vec<Record>>,
    /// Per motion block, its vertical records played in time, one for each record (empty
    /// for a block without `vertical_records`).
    pub verticals: Vec<Vec<Record>>,
    /// (name, SHA-256) of the spec, the model and every record.
    pub inputs: Vec<(String, String)>,
    /// The channel read of every record file of a multi-channel format, in spec order.
    pub channels: Vec<ChannelTaken>,
}

fn read(path: &Path, what: &str) -> Result<Vec<u8>> {
    fs::read(path).map_err(|e| bad(format!("{}: cannot read the {what}: {e}", path.display())))
}

impl Plan {
    /// Reads the spec at `path` and everything it names.
    pub fn load(path: &Path) -> Result<Plan> {
        let shown = path.display().to_string();
        let bytes = read(path, "sweep spec")?;
        let text = String::from_utf8(bytes).map_err(|_| bad(format!("{shown}: the sweep spec is not UTF-8 text")))?;
        let base = path.parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf);
        let mut spec = parse_spec(&text, &shown, &base)?;
        check_keys(&spec)?;
        let mut inputs = vec![("spec".to_string(), sha256_hex(text.as_bytes()))];
        let (model_text, model_name) = model_text(&spec)?;
        inputs.push((model_name.clone(), sha256_hex(model_text.as_bytes())));
        if spec.kinds.is_empty() {
            let m = parse_model(&model_text, &model_name)?;
            spec.kinds.push(m.analysis.kind);
        }
        // Records in g are read with the model's g, as `simulate` reads them.
        let base = parse_model(&model_text, &model_name)?;
        let gravity = base.structure.gravity();
        let mut channels = Vec::new();
        let Loaded {
            horizontal: records,
            vertical: verticals,
        } = load_records(&mut spec, &mut inputs, &mut channels, gravity)?;
        let scales: Vec<Vec<ExcitationScales>> = spec
            .motions
            .iter()
            .zip(records.iter().zip(&verticals))
            .map(|(b, (r, v))| super::sweep_vertical::with_vertical(b, block_scales(&b.motions, r), v))
            .collect();
        let base_given = timestep::given(None, base.dt.as_ref());
        let variants = Variants::check(&spec, model_text, model_name, base_given, &scales)?;
        check_length(&spec, &variants.min_dt, &records, &verticals)?;
        Ok(Plan {
            spec,
            variants,
            records,
            verticals,
            inputs,
            channels,
        })
    }

    /// The PGA of the case's motion as played \[g\].
    fn pga_g(&self, case: &Case, g: f64) -> f64 {
        match case.motion {
            CaseMotion::Record { file, pga_g, scale } => {
                pga_g.unwrap_or_else(|| to_g(self.records[case.block][file].pga() * scale.unwrap_or(1.0), g))
            }
            CaseMotion::Pulse { amplitude_g, .. } | CaseMotion::Harmonic { amplitude_g, .. } => amplitude_g,
            CaseMotion::Synthetic { pga_g, .. } => pga_g,
        }
    }

    /// The time scales of case `case`'s motion, its vertical motion's included, as
    /// `rocking simulate` takes them.
    fn scales(&self, case: &Case) -> ExcitationScales {
        let h = self.horizontal_scales(case);
        match self.vertical_scales(case) {
            Some(v) => h.with_vertical(v),
            None => h,
        }
    }

    /// The time scales of case `case`'s horizontal motion.
    fn horizontal_scales(&self, case: &Case) -> ExcitationScales {
        match case.motion {
            CaseMotion::Record { file, .. } => ExcitationScales::sampled(self.records[case.block][file].dt()),
            CaseMotion::Pulse { period_s, .. } => ExcitationScales::periodic(period_s),
            CaseMotion::Harmonic { frequency_hz, .. } => ExcitationScales::periodic(1.0 / frequency_hz),
            CaseMotion::Synthetic { .. } => ExcitationScales::sampled(SYNTHETIC_DT),
        }
    }

    /// Case `case`'s model at the step it runs at: its variant's given step, else the
    /// automatic one for its motion.
    pub fn system(&self, case: &Case) -> Result<Cow<'_, System>, String> {
        let sys = self.variants.system(&self.spec, case.variant);
        if self.variants.given(&self.spec, case.variant).is_some() {
            return Ok(sys);
        }
        let (sys, _) = timestep::automatic(&sys, &self.scales(case)).map_err(|e| e.to_string())?;
        Ok(Cow::Owned(sys))
    }

    /// What case `case` plays on `sys`, for its row.
    pub fn played(&self, case: &Case, sys: &System) -> Played {
        Played {
            pga_g: Some(self.pga_g(case, sys.gravity())),
            vertical_pga_g: self.vertical_pga_g(case, sys.gravity()),
            dt_s: Some(sys.analysis().dt),
        }
    }

    /// The ground motion of a case, in m/s², with its vertical motion beside it.
    fn motion(&self, case: &Case, g: f64) -> Result<Box<dyn GroundMotion>, rocking::ModelError> {
        let h = self.horizontal_motion(case, g)?;
        Ok(match self.vertical_motion(case, g)? {
            Some(v) => Box::new(WithVertical::new(h, v)),
            None => h,
        })
    }

    /// The horizontal ground motion of a case, in m/s².
    fn horizontal_motion(&self, case: &Case, g: f64) -> Result<Box<dyn GroundMotion>, rocking::ModelError> {
        Ok(match case.motion {
            CaseMotion::Record { file, pga_g, scale } => {
                let mut r = self.records[case.block][file].clone();
                if let Some(f) = scale {
                    r = r.scaled(f)?;
                }
                if let Some(p) = pga_g {
                    r = r.scaled_to_pga(from_g(p, g))?;
                }
                Box::new(r)
            }
            CaseMotion::Pulse {
                shape,
                amplitude_g,
                period_s,
            } => Box::new(Pulse::new(shape, from_g(amplitude_g, g), period_s)?),
            CaseMotion::Harmonic {
                amplitude_g,
                frequency_hz,
                duration_s,
            } => Box::new(Harmonic::new(from_g(amplitude_g, g), frequency_hz, duration_s, 0.0)?),
            CaseMotion::Synthetic {
                seed,
                pga_g,
                duration_s,
            } => Box::new(Synthetic::new(seed, from_g(pga_g, g), duration_s)?.generate()?),
        })
    }

    /// Runs case `n` from rest for its motion plus the block's tail; its summary or why
    /// it could not be computed.
    pub fn run(&self, case: &Case, sys: &System) -> Result<Summary, String> {
        let ground = self.motion(case, sys.gravity()).map_err(|e| e.to_string())?;
        let duration = ground.end_time() + self.spec.motions[case.block].tail_s;
        // With the support's reactions, as `rocking simulate` computes them: the same summary.
        let mut obs = WithReactions(NoHistory);
        simulate(sys, &ground, Initial::AtRest, duration, &mut obs).map_err(|e| e.to_string())
    }

    /// Runs case `n` and returns its row and whether it failed.
    pub fn row(&self, n: usize) -> (String, bool) {
        let case = self.spec.case(n);
        let (sys, result) = match self.system(&case) {
            Ok(sys) => {
                let result = self.run(&case, &sys);
                (sys, result)
            }
            Err(e) => (self.variants.system(&self.spec, case.variant), Err(e)),
        };
        let r = row(
            &self.spec,
            &case,
            self.played(&case, &sys),
            result.as_ref().map_err(String::as_str),
        );
        (r, result.is_err())
    }
}

/// Model variants kept compiled; more are compiled again for each case, so that memory
/// stays bounded however large the `[vary]` grid.
const KEEP_VARIANTS: usize = 4096;

/// The model variants of a sweep, every one checked before the first case.
pub struct Variants {
    kept: Vec<System>,
    model_text: String,
    model_name: String,
    /// The model file's `analysis.dt`, if given.
    base_given: Option<Given>,
    /// How many.
    pub count: usize,
    /// Per motion block, the finest step of any variant under any of its motions \[s\].
    pub min_dt: Vec<f64>,
    /// How many have a given dt coarse for their fastest mode (ω·dt > 0.5), and the first.
    pub coarse: (usize, Option<(Kind, f64, f64)>),
    /// How many (variant, motion) pairs have a given dt coarser than the motion's sample
    /// interval, and the first one's warning.
    pub skips: (usize, Option<String>),
}

impl Variants {
    /// Compiles every variant (bad input names the spec's line) and checks a given step
    /// against every motion (`scales`, per block), keeping the variants if they are few.
    fn check(
        spec: &SweepSpec,
        model_text: String,
        model_name: String,
        base_given: Option<Given>,
        scales: &[Vec<ExcitationScales>],
    ) -> Result<Variants> {
        let count = spec.variant_count();
        let mut v = Variants {
            kept: Vec::new(),
            model_text,
            model_name,
            base_given,
            count,
            min_dt: vec![f64::INFINITY; scales.len()],
            coarse: (0, None),
            skips: (0, None),
        };
        for i in 0..count {
            let sys = v.compile(spec, i)?;
            match v.given(spec, i) {
                Some(g) => v.check_given(&sys, &g, scales)?,
                None => v.note_auto(&sys, scales),
            }
            if count <= KEEP_VARIANTS {
                v.kept.push(sys);
            }
        }
        Ok(v)
    }

    /// Refuses the given step `g` of `sys` if it is refused for one of the motions, notes
    /// it for the warnings and the blocks' finest steps.
    fn check_given(&mut self, sys: &System, g: &Given, scales: &[Vec<ExcitationScales>]) -> Result<()> {
        // The fastest mode under any of the motions (a vertical one excites f2 of the fixed-base pier).
        let w = scales
            .iter()
            .flatten()
            .map(|s| rocking::analysis::timestep::fastest_mode_under(sys, s).omega)
            .fold(sys.fastest_omega(), f64::max);
        let dt = g.step.dt;
        if w * dt > 0.5 {
            self.coarse.0 += 1;
            self.coarse
                .1
                .get_or_insert((sys.analysis().kind, dt, w / std::f64::consts::TAU));
        }
        for (b, block) in scales.iter().enumerate() {
            for s in block {
                timestep::check_given(sys, s, g)?;
                if let Some(w) = timestep::skips_samples(s, g) {
                    self.skips.0 += 1;
                    self.skips.1.get_or_insert(w);
                }
            }
            if !block.is_empty() {
                self.min_dt[b] = self.min_dt[b].min(dt);
            }
        }
        Ok(())
    }

    /// Notes the automatic steps of `sys` under every motion for the blocks' finest steps.
    fn note_auto(&mut self, sys: &System, scales: &[Vec<ExcitationScales>]) {
        for (b, block) in scales.iter().enumerate() {
            for s in block {
                self.min_dt[b] = self.min_dt[b].min(auto_dt(sys, s).dt);
            }
        }
    }

    /// Variant `i`'s given step: a `[vary] dt`, else the model file's, if either is given.
    fn given(&self, spec: &SweepSpec, i: usize) -> Option<Given> {
        let at = spec.vary.iter().position(|v| v.key == "dt" || v.key == "analysis.dt");
        let Some(at) = at else {
            return self.base_given.clone();
        };
        let (values, _) = spec.variant(i);
        let vary = &spec.vary[at];
        let location = format!("{}:{}", spec.source, vary.line);
        Some(Given {
            what: format!("{location}: [vary] {} = {}", vary.key, values[at]),
            step: Step {
                dt: values[at],
                source: Source::File(location),
            },
        })
    }

    fn compile(&self, spec: &SweepSpec, i: usize) -> Result<System> {
        let (values, kind) = spec.variant(i);
        let m = variant(spec, &self.model_text, &self.model_name, &values, Some(kind))?;
        System::new(&m.structure, &m.analysis).map_err(|e| {
            bad(format!(
                "{}: {} with kind = {}: {e}",
                spec.source,
                self.model_name,
                kind.name()
            ))
        })
    }

    /// Variant `i`'s compiled model.
    pub fn system(&self, spec: &SweepSpec, i: usize) -> Cow<'_, System> {
        match self.kept.get(i) {
            Some(s) => Cow::Borrowed(s),
            None => Cow::Owned(
                self.compile(spec, i)
                    .expect("every variant was checked before the first case"),
            ),
        }
    }
}

/// The most grid steps one case may take: about half a minute of computing.
const STEP_LIMIT: f64 = 1e8;

/// The time scales of every motion of a block (`records`: its records as played).
fn block_scales(motions: &Motions, records: &[Record]) -> Vec<ExcitationScales> {
    match motions {
        Motions::Records { .. } => records.iter().map(|r| ExcitationScales::sampled(r.dt())).collect(),
        Motions::Pulse { period_s, .. } => period_s.iter().map(|&t| ExcitationScales::periodic(t)).collect(),
        Motions::Harmonic { frequency_hz, .. } => frequency_hz
            .iter()
            .map(|&f| ExcitationScales::periodic(1.0 / f))
            .collect(),
        Motions::Synthetic { .. } => vec![ExcitationScales::sampled(SYNTHETIC_DT)],
    }
}

/// Refuses a block whose longest case would take more than [`STEP_LIMIT`] steps at the
/// finest step of its cases (`min_dt`, per block; a typo such as `duration = 1e9`), its
/// vertical motion (`verticals`: the vertical records) included.
fn check_length(spec: &SweepSpec, min_dt: &[f64], records: &[Vec<Record>], verticals: &[Vec<Record>]) -> Result<()> {
    for (((b, recs), vertical), &dt) in spec.motions.iter().zip(records).zip(verticals).zip(min_dt) {
        let motion = match &b.motions {
            Motions::Records { .. } => recs.iter().map(|r| r.end_time()).fold(0.0, f64::max),
            Motions::Pulse { shapes, period_s, .. } => {
                let longest = period_s.iter().copied().fold(0.0, f64::max);
                let ricker = shapes.contains(&rocking::excitation::PulseShape::Ricker);
                if ricker {
                    4.0 * longest
                } else {
                    longest
                }
            }
            Motions::Harmonic { duration_s, .. } | Motions::Synthetic { duration_s, .. } => *duration_s,
        };
        let motion = motion.max(super::sweep_vertical::longest(b, vertical));
        let steps = (motion + b.tail_s) / dt;
        if steps > STEP_LIMIT {
            return Err(bad(format!(
                "{}:{}: [[motion]]: its longest case lasts {} s, {steps:.3e} steps at dt = {dt} s: more than {STEP_LIMIT:e}; shorten the motion or the tail",
                spec.source,
                b.line,
                motion + b.tail_s
            )));
        }
    }
    Ok(())
}

/// The model file's text and its name.
fn model_text(spec: &SweepSpec) -> Result<(String, String)> {
    match &spec.model {
        ModelSource::Preset(name) => {
            let text = presets::preset_toml(name).ok_or_else(|| {
                bad(format!(
                    "{}: [model] preset = \"{name}\": unknown preset, expected one of {}",
                    spec.source,
                    presets::names().join(", ")
                ))
            })?;
            Ok((text, format!("preset `{name}`")))
        }
        ModelSource::File { written, path } => {
            let bytes = read(path, "model file")?;
            let text = String::from_utf8(bytes)
                .map_err(|_| bad(format!("{}: the model file is not UTF-8 text", path.display())))?;
            Ok((text, written.clone()))
        }
    }
}

/// The records of every block as played in time: the horizontal ones, and the vertical
/// ones (`vertical_records`, one for each horizontal one; empty for a block without).
struct Loaded {
    /// Per block, its records \[m/s²\] (empty for a block of another motion).
    horizontal: Vec<Vec<Record>>,
    /// Per block, its vertical records \[m/s²\], positive upward (empty without).
    vertical: Vec<Vec<Record>>,
}

/// Reads and plays in time every record of every block (listing `records_dir` folders),
/// its vertical records too; the channel read of each file of a multi-channel format goes
/// to `channels`.
fn load_records(
    spec: &mut SweepSpec,
    inputs: &mut Vec<(String, String)>,
    channels: &mut Vec<ChannelTaken>,
    gravity: f64,
) -> Result<Loaded> {
    let mut out = Loaded {
        horizontal: Vec::new(),
        vertical: Vec::new(),
    };
    let source = spec.source.clone();
    for block in &mut spec.motions {
        let Motions::Records {
            files,
            dir,
            time_scale,
            format,
            units,
            channels: named,
            ..
        } = &mut block.motions
        else {
            out.horizontal.push(Vec::new());
            out.vertical.push(Vec::new());
            continue;
        };
        let opts = ReadOptions {
            format: *format,
            units: *units,
            gravity: Some(gravity),
            ..ReadOptions::default()
        };
        if let Some(d) = dir {
            *files = list_records(d, &opts)?;
        }
        check_named(&source, named, files, Read::Horizontal)?;
        let mut reader = Reader {
            source: &source,
            line: block.line,
            opts,
            time_scale: *time_scale,
            inputs,
            channels,
        };
        let played = files
            .iter()
            .map(|f| reader.play(f, named, Read::Horizontal))
            .collect::<Result<_>>()?;
        out.horizontal.push(played);
        let vertical = match &block.vertical {
            Some(VerticalMotion::Records { files, channels }) => {
                check_named(&source, channels, files, Read::Vertical)?;
                files
                    .iter()
                    .map(|f| reader.play(f, channels, Read::Vertical))
                    .collect::<Result<_>>()?
            }
            _ => Vec::new(),
        };
        out.vertical.push(vertical);
    }
    Ok(out)
}

/// What reading the record files of a block needs, and what it keeps of them.
struct Reader<'a> {
    /// The spec, as named in messages.
    source: &'a str,
    /// The block's line.
    line: usize,
    /// The block's format and units, the model's g.
    opts: ReadOptions,
    /// The block's `time_scale` \[-\].
    time_scale: f64,
    /// (name, SHA-256) of every input.
    inputs: &'a mut Vec<(String, String)>,
    /// The channel read of each file of several channels.
    channels: &'a mut Vec<ChannelTaken>,
}

impl Reader<'_> {
    /// Reads `f` as the motion `read`, at the channel `named` gives it, and plays it in time.
    fn play(&mut self, f: &RecordFile, named: &[NamedChannel], read: Read) -> Result<Record> {
        let bytes = self::read(&f.path, "record")?;
        self.inputs.push((f.name.clone(), sha256_hex(&bytes)));
        let named = named.iter().find(|n| n.file == f.name);
        let opts = ReadOptions {
            channel: named.map(|n| n.channel),
            ..self.opts
        };
        let shown = f.path.display().to_string();
        let gr = read_bytes(&bytes, &shown, &opts)?;
        if let Some(w) = gr.coarse_dt_warning() {
            eprintln!("warning: {shown}: {w}");
        }
        if let Some(taken) = ChannelTaken::of(&gr, f, named.is_some(), read) {
            taken.check(self.source, self.line)?;
            self.channels.push(taken);
        }
        let rec = gr.to_record().with_context(|| shown.clone())?;
        rec.time_scaled(self.time_scale).context("time_scale")
    }
}

/// Every file of `dir` that reads as a record, by name; the others are named on stderr.
fn list_records(dir: &Path, opts: &ReadOptions) -> Result<Vec<RecordFile>> {
    let entries = fs::read_dir(dir).map_err(|e| bad(format!("{}: cannot list records_dir: {e}", dir.display())))?;
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok())
        .filter(|e| e.file_type().is_ok_and(|t| t.is_file()))
        .filter_map(|e| e.file_name().into_string().ok())
        .filter(|n| !n.starts_with('.'))
        .collect();
    names.sort();
    let mut out = Vec::new();
    for name in names {
        let path = dir.join(&name);
        match fs::read(&path).map(|b| read_bytes(&b, &name, opts)) {
            Ok(Ok(_)) => out.push(RecordFile { name, path }),
            Ok(Err(e)) => eprintln!("note: records_dir: skipped {name}: not a record ({e})"),
            Err(e) => eprintln!("note: records_dir: skipped {name}: {e}"),
        }
    }
    if out.is_empty() {
        return Err(bad(format!("{}: records_dir holds no readable record", dir.display())));
    }
    Ok(out)
}
