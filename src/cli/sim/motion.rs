//! The motions `imu-sim` knows, as flags, and the checked motion they build.

use std::path::{Path, PathBuf};

use clap::Subcommand;

use crate::error::{Error, Result};
use crate::sim::kinematics::from_euler;
use crate::sim::motions::{self, Motion, Waypoint, walk::WalkParams};
use crate::sim::{STREAM_MOTION, rng};
use crate::table::{ReadOptions, TableReader};

/// The motions `imu-sim` knows.
#[derive(Debug, Clone, Subcommand)]
pub enum MotionArgs {
    /// Held still in one orientation (noise studies); streams in constant memory.
    Static {
        /// Orientation as roll,pitch,yaw in degrees (ZYX).
        #[arg(long, default_value = "0,0,0", value_name = "R,P,Y")]
        rpy: String,
        /// Length, s.
        #[arg(long, default_value_t = 60.0, value_parser = crate::cli::parse::seconds)]
        duration: f64,
    },
    /// Static orientations spread over the sphere joined by smooth rotations (thesis 3.2.3).
    Multipos {
        /// Number of orientations (the first is level).
        #[arg(long, default_value_t = 20, value_parser = crate::cli::parse::count::<1, 100000>)]
        positions: usize,
        /// Time held in each orientation, s.
        #[arg(long, default_value_t = 2.0, value_parser = crate::cli::parse::seconds)]
        hold: f64,
        /// Time of each rotation, s.
        #[arg(long, default_value_t = 1.5, value_parser = crate::cli::parse::seconds)]
        turn: f64,
        /// Initial rest in the first (level) orientation, s.
        #[arg(long, default_value_t = 5.0, value_parser = crate::cli::parse::seconds_or_zero)]
        rest: f64,
    },
    /// The Ferraris calibration session (imucal's order): the six faces held after an
    /// initial rest, then a turn of known angle about each axis while it points up.
    Ferraris {
        /// Initial rest with +z up, s.
        #[arg(long, default_value_t = 3.0, value_parser = crate::cli::parse::seconds_or_zero)]
        rest: f64,
        /// Time held on each face and after each turn, s.
        #[arg(long, default_value_t = 4.0, value_parser = crate::cli::parse::seconds)]
        hold: f64,
        /// Time of each move between faces, s.
        #[arg(long = "move", default_value_t = 2.0, value_name = "S", value_parser = crate::cli::parse::seconds)]
        move_time: f64,
        /// Time of each turn, s (4 s for 360° is about hand speed).
        #[arg(long, default_value_t = 4.0, value_parser = crate::cli::parse::seconds)]
        turn: f64,
        /// Angle of each turn, degrees (negative for clockwise).
        #[arg(long, default_value_t = 360.0, allow_negative_numbers = true, value_parser = crate::cli::parse::finite)]
        angle: f64,
    },
    /// The thesis's horizontal square: translation only, pauses at the corners.
    Square {
        /// Side, m.
        #[arg(long, default_value_t = 0.6, value_parser = crate::cli::parse::above_zero)]
        side: f64,
        /// Time per side, s (minimum-jerk legs).
        #[arg(long, default_value_t = 2.0, value_parser = crate::cli::parse::above_zero)]
        leg: f64,
        /// Pause at each corner, s.
        #[arg(long, default_value_t = 1.0, value_parser = crate::cli::parse::seconds_or_zero)]
        pause: f64,
        /// Rest at the start and the end, s.
        #[arg(long, default_value_t = 2.0, value_parser = crate::cli::parse::seconds_or_zero)]
        rest: f64,
        /// Tilt of the frame about x, degrees (the unlevelled surface of thesis fig. 3.11).
        #[arg(long, default_value_t = 0.0, value_parser = crate::cli::parse::finite)]
        tilt: f64,
    },
    /// A turntable: the sensor on an arm rotating about z (the thesis's centrifuge).
    Circle {
        /// Arm radius, m.
        #[arg(long, default_value_t = 0.22, value_parser = crate::cli::parse::above_zero)]
        radius: f64,
        /// Turns at full speed.
        #[arg(long, default_value_t = 3.0, value_parser = crate::cli::parse::above_zero)]
        turns: f64,
        /// Time per turn at full speed, s.
        #[arg(long, default_value_t = 2.0, value_parser = crate::cli::parse::seconds)]
        period: f64,
        /// Spin-up and spin-down time, s.
        #[arg(long, default_value_t = 2.0, value_parser = crate::cli::parse::finite)]
        spin: f64,
        /// Rest at the start and the end, s.
        #[arg(long, default_value_t = 2.0, value_parser = crate::cli::parse::seconds_or_zero)]
        rest: f64,
    },
    /// A level figure-eight with the sensor heading along the path.
    Figure8 {
        /// Half-width of the figure, m.
        #[arg(long, default_value_t = 1.0, value_parser = crate::cli::parse::above_zero)]
        size: f64,
        /// Laps at full speed.
        #[arg(long, default_value_t = 2.0, value_parser = crate::cli::parse::above_zero)]
        laps: f64,
        /// Time per lap at full speed, s.
        #[arg(long, default_value_t = 8.0, value_parser = crate::cli::parse::seconds)]
        period: f64,
        /// Speed-up and slow-down time, s.
        #[arg(long, default_value_t = 2.0, value_parser = crate::cli::parse::seconds_or_zero)]
        ramp: f64,
        /// Rest at the start and the end, s.
        #[arg(long, default_value_t = 2.0, value_parser = crate::cli::parse::seconds_or_zero)]
        rest: f64,
    },
    /// A foot-mounted gait: stances at rest, swings with lift and pitch.
    Walk {
        /// Steps of this foot.
        #[arg(long, default_value_t = 50, value_parser = crate::cli::parse::count::<1, 1000000>)]
        steps: usize,
        /// Forward distance per step, m.
        #[arg(long, default_value_t = 0.7, value_parser = crate::cli::parse::above_zero)]
        stride: f64,
        /// Swing time, s.
        #[arg(long, default_value_t = 0.4, value_parser = crate::cli::parse::seconds)]
        swing: f64,
        /// Stance time, s.
        #[arg(long, default_value_t = 0.6, value_parser = crate::cli::parse::seconds)]
        stance: f64,
        /// Peak foot lift, m.
        #[arg(long, default_value_t = 0.1, value_parser = crate::cli::parse::at_least_zero)]
        lift: f64,
        /// Peak pitch of the foot in swing, degrees.
        #[arg(long, default_value_t = 30.0, value_parser = crate::cli::parse::finite)]
        pitch: f64,
        /// Walking direction from +x, degrees.
        #[arg(long, default_value_t = 0.0, value_parser = crate::cli::parse::finite)]
        heading: f64,
        /// Rest before the first and after the last step, s.
        #[arg(long, default_value_t = 2.0, value_parser = crate::cli::parse::seconds_or_zero)]
        rest: f64,
    },
    /// A smooth motion through a CSV of `t,px,py,pz[,roll,pitch,yaw]` (s, m, degrees).
    Waypoints {
        /// The waypoint file.
        file: PathBuf,
    },
}

pub(super) fn positive(v: f64, what: &str) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::usage(format!(
            "{what} must be a positive number, not {v}"
        )))
    }
}

pub(super) fn non_negative(v: f64, what: &str) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::usage(format!(
            "{what} must be zero or positive, not {v}"
        )))
    }
}

/// Builds the motion from its arguments; `seed` drives the `multipos` orientations.
pub fn build_motion(motion: &MotionArgs, seed: u64) -> Result<Box<dyn Motion>> {
    Ok(match motion {
        MotionArgs::Static { rpy, duration } => {
            let [r, p, y] = crate::cli::parse::vec3(rpy, "--rpy", "three numbers a,b,c")?;
            Box::new(motions::StaticPose {
                q: from_euler(r.to_radians(), p.to_radians(), y.to_radians()),
                duration: positive(*duration, "--duration")?,
            })
        }
        MotionArgs::Multipos {
            positions,
            hold,
            turn,
            rest,
        } => {
            if *positions < 2 {
                return Err(Error::usage("--positions must be at least 2"));
            }
            let qs = motions::spread_orientations(*positions, &mut rng(seed, STREAM_MOTION));
            Box::new(motions::MultiPosition::new(
                qs,
                positive(*rest, "--rest")?,
                positive(*hold, "--hold")?,
                positive(*turn, "--turn")?,
            ))
        }
        MotionArgs::Ferraris {
            rest,
            hold,
            move_time,
            turn,
            angle,
        } => {
            if !angle.is_finite() || *angle == 0.0 {
                return Err(Error::usage(format!(
                    "--angle must be a non-zero number of degrees, not {angle}"
                )));
            }
            Box::new(motions::ferraris(
                positive(*rest, "--rest")?,
                positive(*hold, "--hold")?,
                positive(*move_time, "--move")?,
                positive(*turn, "--turn")?,
                angle.to_radians(),
            ))
        }
        MotionArgs::Square {
            side,
            leg,
            pause,
            rest,
            tilt,
        } => Box::new(motions::Square::new(
            positive(*side, "--side")?,
            positive(*leg, "--leg")?,
            non_negative(*pause, "--pause")?,
            non_negative(*rest, "--rest")?,
            tilt.to_radians(),
        )),
        MotionArgs::Circle {
            radius,
            turns,
            period,
            spin,
            rest,
        } => Box::new(motions::Circle::new(
            positive(*radius, "--radius")?,
            non_negative(*turns, "--turns")?,
            positive(*period, "--period")?,
            positive(*spin, "--spin")?,
            non_negative(*rest, "--rest")?,
        )),
        MotionArgs::Figure8 {
            size,
            laps,
            period,
            ramp,
            rest,
        } => Box::new(motions::Figure8::new(
            positive(*size, "--size")?,
            non_negative(*laps, "--laps")?,
            positive(*period, "--period")?,
            positive(*ramp, "--ramp")?,
            non_negative(*rest, "--rest")?,
        )),
        MotionArgs::Walk {
            steps,
            stride,
            swing,
            stance,
            lift,
            pitch,
            heading,
            rest,
        } => Box::new(motions::Walk::new(WalkParams {
            steps: *steps,
            stride: non_negative(*stride, "--stride")?,
            swing: positive(*swing, "--swing")?,
            stance: positive(*stance, "--stance")?,
            lift: non_negative(*lift, "--lift")?,
            pitch: pitch.to_radians(),
            heading: heading.to_radians(),
            rest: non_negative(*rest, "--rest")?,
        })),
        MotionArgs::Waypoints { file } => Box::new(motions::Waypoints::new(read_waypoints(file)?)?),
    })
}

fn read_waypoints(path: &Path) -> Result<Vec<Waypoint>> {
    let file = crate::cli::open(path)?;
    let mut r = TableReader::new(file, &ReadOptions::default())?;
    let cols = r.require(&["t", "px", "py", "pz"])?;
    let angles: Vec<Option<usize>> = ["roll", "pitch", "yaw"]
        .iter()
        .map(|c| r.column(c))
        .collect();
    let mut out = Vec::new();
    while r.read()? {
        let mut rpy = [0.0; 3];
        for (k, c) in angles.iter().enumerate() {
            if let Some(i) = c {
                rpy[k] = r.f64(*i)?.to_radians();
            }
        }
        out.push(Waypoint {
            t: r.f64(cols[0])?,
            p: [r.f64(cols[1])?, r.f64(cols[2])?, r.f64(cols[3])?],
            rpy,
        });
    }
    Ok(out)
}
