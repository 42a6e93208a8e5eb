//! What the two float builds of the reference (gait-f64 and gait-f32,
//! one source) replay of the golden scenarios, written once for both:
//! [`crate::reference`] and [`crate::reference32`] are this for each.

/// The replay functions for the float engine crate `$engine`.
macro_rules! float_replay {
    ($engine:ident) => {
        use crate::{Action, Scenario, Segment};
        use core::fmt::{self, Write};
        use $engine::{Command, Config, ConfigError, Gait, Plan, Real, Sample, Walker};

        /// The golden configuration for the reference engine: the fixed one's
        /// values exactly, so that both engines walk the same scenario (Drake's
        /// decimal limits, 0.05 m/s per cycle say, are not Q16.16 numbers; with
        /// them the f64 walker needed one more cycle to stop).
        pub fn gait() -> Result<Gait, ConfigError> {
            // From the configuration, not the validated `crate::GAIT`: a float
            // engine's firmware would carry its 2 KB of tables for nothing.
            let fixed = crate::config();
            let n = gait_types::ticks_per_step(fixed.cycle_time.to_bits(), fixed.tick.to_bits());
            values(&fixed, n as u16).validate()
        }

        /// The configuration with exactly the values of a validated fixed one
        /// (Q16.16 bits / 2^16); the tick is the one the fixed tables use, T/(2n).
        pub fn config(g: &gait_fixed::Gait) -> Config {
            values(g.config(), g.ticks_per_step())
        }

        /// The configuration with the values of `fixed`, whose steps have
        /// `ticks_per_step` ticks.
        fn values(fixed: &gait_fixed::Config, ticks_per_step: u16) -> Config {
            let mut c = Config::drake();
            for f in gait_fixed::Field::ALL {
                // Exact: every golden value is below 2^24 grid units.
                c.set(f, fixed.get(f).to_bits() as Real / 65536.0);
            }
            c.tick = c.cycle_time / Real::from(2 * ticks_per_step);
            c.yaw_split = fixed.yaw_split;
            c.body.servo_zero = fixed.body.servo_zero;
            c.body.servo_direction = fixed.body.servo_direction;
            c
        }

        /// A segment's command (Q16.16 bits / 2^16, exact).
        pub fn command(seg: &Segment) -> Command {
            let [f, s, t] = seg.command.map(|b| b as Real / 65536.0);
            Command::new(f, s, t)
        }

        /// Applies a segment's command and action; `true` when the walker refused.
        pub fn begin(w: &mut Walker, seg: &Segment) -> bool {
            let _ = w.command(command(seg));
            match seg.action {
                Action::Walk => false,
                Action::Start => w.start().is_err(),
                Action::Stop => w.stop().is_err(),
            }
        }

        /// The words of a plan line: the cycle, the limits, then the floats' bits.
        pub fn plan_words(p: &Plan) -> [u64; 11] {
            [
                u64::from(p.cycle),
                u64::from(p.limits.bits()),
                u64::from(p.left.position.x.to_bits()),
                u64::from(p.left.position.y.to_bits()),
                u64::from(p.left.yaw.to_bits()),
                u64::from(p.right.position.x.to_bits()),
                u64::from(p.right.position.y.to_bits()),
                u64::from(p.right.yaw.to_bits()),
                u64::from(p.end.position.x.to_bits()),
                u64::from(p.end.position.y.to_bits()),
                u64::from(p.end.velocity.x.to_bits()),
            ]
        }

        /// The words of a sample line.
        pub fn sample_words(s: &Sample) -> [u64; 8] {
            [
                u64::from(s.tick),
                u64::from(s.com.position.x.to_bits()),
                u64::from(s.com.position.y.to_bits()),
                u64::from(s.com.velocity.x.to_bits()),
                u64::from(s.zmp_point_mass.y.to_bits()),
                u64::from(s.left.position.x.to_bits()),
                u64::from(s.right.z.to_bits()),
                u64::from(s.yaw.to_bits()),
            ]
        }

        /// Writes a tag and 16-digit hex words, with `write_char` only.
        pub fn write_line(out: &mut impl Write, tag: char, words: &[u64]) -> fmt::Result {
            crate::write_hex(out, tag, words.iter().copied(), 16)
        }

        /// Replays `scenario` with the reference engine, writing its lines.
        pub fn replay(gait: &Gait, scenario: &Scenario, out: &mut impl Write) -> fmt::Result {
            let mut w = Walker::new(gait);
            for seg in scenario.segments {
                if begin(&mut w, seg) {
                    write_line(
                        out,
                        crate::protocol::REFERENCE_REFUSED,
                        &[u64::from(w.clock())],
                    )?;
                }
                for _ in 0..seg.ticks {
                    let t = w.tick();
                    if let Some(p) = &t.plan {
                        write_line(out, crate::protocol::REFERENCE_PLAN, &plan_words(p))?;
                    }
                    write_line(
                        out,
                        crate::protocol::REFERENCE_SAMPLE,
                        &sample_words(&t.sample),
                    )?;
                }
            }
            Ok(())
        }

        /// Replays every golden scenario ([`crate::SCENARIOS`]), each
        /// after its scenario line, then the end line: the reference's
        /// whole output, as a chip prints it and the host checks it.
        pub fn replay_all(gait: &Gait, out: &mut impl Write) -> fmt::Result {
            for s in &crate::SCENARIOS {
                crate::protocol::scenario_line(out, s.name)?;
                replay(gait, s, out)?;
            }
            out.write_str(crate::protocol::END)
        }
    };
}
pub(crate) use float_replay;
