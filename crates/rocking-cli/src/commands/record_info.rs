//! `rocking record-info`: what a ground-motion record holds.

use super::record_spectrum;
use crate::args::RecordInfoArgs;
use crate::error::bad;
use crate::motion;
use anyhow::{Context, Result};
use rocking::excitation::response_spectrum::ResponseSpectrum;
use rocking::units::{to_g, DEFAULT_GRAVITY};
use rocking_io::record_info::{record_info_json, spectrum_json};
use rocking_io::records::GroundRecord;

/// Prints what the record file holds (format, units, steps, intensity measures in g of the
/// default gravity) as text or JSON, with its elastic response spectrum when asked (and its
/// files under --out, complete before anything is printed); refuses options of playing a
/// record.
pub fn run(a: &RecordInfoArgs) -> Result<()> {
    for (name, given) in [
        ("--time-scale", a.record.time_scale.is_some()),
        ("--tail", a.record.tail.is_some()),
    ] {
        if given {
            return Err(bad(format!(
                "{name} does not apply to record-info: it describes the record as the file holds it (give {name} to simulate or compare)"
            )));
        }
    }
    let options = if a.spectrum {
        Some((
            record_spectrum::damping(a.damping)?,
            record_spectrum::periods(a.periods.as_deref())?,
        ))
    } else {
        None
    };
    // One g in every output: the models' default g, which simulate and compare also use to
    // read values in g and to write accelerations in g.
    let g = DEFAULT_GRAVITY;
    let rec = motion::read(&a.file, &a.record, g)?;
    let spectrum = match options {
        Some((zeta, periods)) => {
            let played = rec.to_record().context("the record")?;
            Some(record_spectrum::compute(&played, &periods, zeta)?)
        }
        None => None,
    };
    let wrote = match (&spectrum, &a.out) {
        (Some(s), Some(dir)) => Some(record_spectrum::write_out(dir, s, g)?),
        _ => None,
    };
    if a.json {
        let mut v = record_info_json(&a.file.display().to_string(), &rec, g);
        if let Some(s) = &spectrum {
            v["spectrum"] = spectrum_json(s, g);
        }
        println!("{}", serde_json::to_string_pretty(&v)?);
        // stdout holds the JSON alone.
        if let Some(w) = wrote {
            eprintln!("{w}");
        }
        return Ok(());
    }
    print_text(a, &rec, g, spectrum.as_ref());
    if let Some(w) = wrote {
        println!("{w}");
    }
    Ok(())
}

/// The description as text, intensity measures in multiples of `g` \[m/s²\].
fn print_text(a: &RecordInfoArgs, rec: &GroundRecord, g: f64, spectrum: Option<&ResponseSpectrum>) {
    let im = rec.intensity();
    println!("{}", a.file.display());
    if let Some(t) = &rec.title {
        println!("  {t}");
    }
    let units = if rec.units_stated_in_file {
        "stated in the file"
    } else {
        "as given"
    };
    println!("format            {}", rec.format.name());
    println!("units             {} ({units})", rec.units.name());
    if rec.channels > 1 {
        println!("channel           {} of {}", rec.channel.unwrap_or(1), rec.channels);
    }
    println!("npts              {}", im.npts);
    println!("dt                {} s", im.dt);
    println!("duration          {:.4} s", im.duration);
    println!(
        "PGA               {:.6} g ({:.5} m/s²) at t = {:.4} s",
        to_g(im.pga, g),
        im.pga,
        im.pga_time
    );
    println!("g                 {g} m/s² (the models' default g, used for every value in g)");
    println!("PGV               {:.5} m/s", im.pgv);
    println!("PGD               {:.5} m", im.pgd);
    println!("Arias intensity   {:.5} m/s", im.arias);
    println!("D5-95             {:.4} s", im.d5_95);
    println!("(PGV and PGD by trapezoidal integration from rest, no baseline correction)");
    if let Some(s) = spectrum {
        record_spectrum::print_table(s, g);
    }
}
