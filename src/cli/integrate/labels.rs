//! The rests imu-integrate labels itself when the input has no `still` column.

use super::{NAME, Plan};
use crate::detect::auto;
use crate::detect::labeller::{self, Labeller};
use crate::error::Result;
use crate::nav::rest::Rest;
use crate::sensor::Sample as Reading;

/// Labels the rests of a whole record: foot-mounted records with OpenShoe's foot
/// settings, others with the attitude-aided test over 0.2 s at the noise floor, whose
/// stretches that are not at rest are then called moving (detect::auto).
pub(super) fn auto_labels(
    plan: &Plan,
    rest: &Rest,
    samples: &[Reading],
) -> Result<Vec<(bool, f64)>> {
    let g = plan.nav.g;
    let kind = auto::kind_of(samples, g);
    let config = match kind {
        auto::Kind::FootMounted => labeller::Config {
            g,
            ..labeller::Config::foot()
        },
        auto::Kind::Other => plan.labels,
    };
    let mut labeller: Labeller<()> = Labeller::new(&config, rest, rest.gyro_bias())
        .map_err(|e| crate::cli::not_still(plan.init_rest.unwrap_or(rest.duration()), e))?;
    let mut out = Vec::with_capacity(samples.len());
    for s in samples {
        labeller.push(*s, ());
        out.extend(std::iter::from_fn(|| labeller.pop()).map(|l| (l.still, l.stat)));
    }
    labeller.finish();
    out.extend(std::iter::from_fn(|| labeller.pop()).map(|l| (l.still, l.stat)));
    let mut still: Vec<bool> = out.iter().map(|x| x.0).collect();
    let dropped = match kind {
        auto::Kind::FootMounted => 0,
        auto::Kind::Other => auto::verify(samples, &mut still, g, rest.gyro_bias()),
    };
    let share = still.iter().filter(|&&s| s).count() as f64 / still.len().max(1) as f64;
    let what = match kind {
        auto::Kind::FootMounted => {
            "for a foot-mounted sensor (glrt over 0.025 s, OpenShoe's threshold)"
        }
        auto::Kind::Other => "by the attitude-aided test over 0.2 s at the noise floor",
    };
    let mut line = format!(
        "rests labelled {what}: {:.1} % of the samples still",
        100.0 * share
    );
    if dropped > 0 {
        line.push_str(&format!(" ({dropped} stretches that were moving left out)"));
    }
    crate::cli::note(NAME, &line);
    if let Some(why) = implausible(samples, &still, rest, g) {
        crate::cli::warn(
            NAME,
            &format!("{why}: label the rests with imu-detect and check them"),
        );
    }
    Ok(still
        .into_iter()
        .zip(out)
        .map(|(s, (_, stat))| (s, stat))
        .collect())
}

/// Why a labelling cannot be right, if it cannot: no rest after the initial one, or
/// nearly everything still while the accelerometer shows motion.
fn implausible(samples: &[Reading], still: &[bool], rest: &Rest, g: f64) -> Option<String> {
    let share = still.iter().filter(|&&s| s).count() as f64 / still.len().max(1) as f64;
    let moving = samples
        .iter()
        .any(|s| (s.f.norm() - g).abs() > 10.0 * rest.sd_a().max(0.01));
    let after: usize = samples
        .iter()
        .zip(still)
        .filter(|(s, st)| **st && s.t > rest.end + 1.0)
        .count();
    if share > 0.9 && moving {
        Some(format!(
            "{:.0} % of the samples are called still while the accelerometer shows motion",
            100.0 * share
        ))
    } else if after == 0 && samples.last().is_some_and(|s| s.t > rest.end + 5.0) {
        Some("no rest after the initial one: the trajectory drifts freely".to_string())
    } else {
        None
    }
}
