//! imukit as a library: the thesis's 0.6 m square simulated with a calibrated MPU-9250,
//! its rests labelled, integrated with zero-velocity updates and smoothed, and compared
//! with the truth — without the command-line tools.
//!
//! Run with `cargo run --example library`.

use imukit::detect::labeller::{Config, Labeller, Threshold, WindowLength};
use imukit::detect::stats::Detector;
use imukit::eval::{Trajectory, compare};
use imukit::nav::navigator::{Aided, tracker};
use imukit::nav::rest::Rest;
use imukit::nav::smooth::smooth;
use imukit::nav::zupt;
use imukit::sensor::{AccelRange, GyroRange, Preset, Sample, SensorParams};
use imukit::sim::Simulator;
use imukit::sim::motions::Square;

const G: f64 = 9.80665;
const RATE: f64 = 200.0;

fn main() {
    // 0.6 m sides in 2 s each, 1 s pauses at the corners, 2 s rests at both ends.
    let motion = Square::new(0.6, 2.0, 1.0, 2.0, 0.0);
    let sensor = SensorParams::preset(
        Preset::Mpu9250Calibrated,
        AccelRange::G2,
        GyroRange::Dps250,
        G,
    );
    let mut samples = Vec::new();
    let mut truth = Trajectory::default();
    for s in Simulator::new(motion, sensor, RATE, 1) {
        let v = s.reading.si;
        samples.push(Sample::from_row(s.t, v));
        truth.t.push(s.t);
        truth.p.push(s.truth.p);
    }

    // The first second is at rest: it levels the sensor and gives the noise floor.
    let head: Vec<Sample> = samples.iter().take_while(|s| s.t <= 1.0).copied().collect();
    let rest = Rest::of(&head).expect("a second of samples");

    // Rests: the attitude-aided GLRT over 0.2 s, long enough to see through the legs'
    // constant-velocity middles.
    let config = Config {
        detector: Detector::Aided,
        window: WindowLength::Seconds(0.2),
        threshold: Threshold::FalseAlarm(1e-3),
        g: G,
        ..Config::default()
    };
    let mut labeller = Labeller::new(&config, &rest, rest.gyro_bias()).expect("a still rest");
    let mut labelled = Vec::with_capacity(samples.len());
    for s in &samples {
        labeller.push(*s, ());
        labelled.extend(std::iter::from_fn(|| labeller.pop()).map(|l| l.still));
    }
    labeller.finish();
    labelled.extend(std::iter::from_fn(|| labeller.pop()).map(|l| l.still));
    let still = labelled.iter().filter(|&&s| s).count();

    // The zero-velocity aided filter from the rest, smoothed over the whole record.
    let input: Vec<zupt::Sample> = samples
        .iter()
        .zip(&labelled)
        .map(|(s, &still)| zupt::Sample {
            t: s.t,
            f: s.f,
            w: s.w,
            still,
            attitude: None,
        })
        .collect();
    let filter = tracker(&Aided::default(), G, &rest, rest.level());
    let states = smooth(filter, &input, false);
    let estimate = Trajectory {
        t: samples.iter().map(|s| s.t).collect(),
        p: states.iter().map(|s| s.nav.p).collect(),
        q: None,
    };

    let report = compare(&truth, &estimate, false);
    println!(
        "square of 0.6 m, {} samples, {} labelled still: RMSE {:.1} mm, final error {:.1} mm",
        samples.len(),
        still,
        1e3 * report.rmse,
        1e3 * report.final_error
    );
}
