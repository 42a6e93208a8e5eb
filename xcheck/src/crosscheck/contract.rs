//! The one contract of the two engines, as checks a test or a fuzz target
//! calls: the same verdict on every configuration.

use crate::crosscheck::Error;
use gait_f64 as r;
use gait_fixed as x;
use r::{ConfigError, Field};

/// The fixed engine's configuration for `c`: each value at its nearest
/// Q16.16 value, saturating (NaN to 0: [`crate::crosscheck::convert::q`]), and the first field no Q16.16
/// value stands for (NaN, infinite, or past +-32768).
pub fn representable(c: &r::Config) -> (x::Config, Option<Field>) {
    let q = crate::crosscheck::convert::config_q(c);
    let mut first = None;
    for f in Field::ALL {
        let v = c.get(f);
        if r::config::grid(v).is_err() {
            first = first.or(Some(f));
        }
    }
    (q, first)
}

/// Both engines' verdicts on `c` (the reference on the values as given,
/// the fixed engine on their Q16.16 values): the common verdict, or what
/// differs. Where a value has no Q16.16 value, the reference must refuse
/// it (or an earlier field) for the reason [`r::config::grid`] gives, and
/// the fixed engine must agree on any earlier field.
pub fn verdict(c: &r::Config) -> Result<Option<ConfigError>, Error> {
    let vr = c.validate().err();
    let (q, unrepresentable) = representable(c);
    let vx = q.validate().err();
    let differ = || Error::Verdicts {
        fixed: vx,
        reference: vr,
        config: Box::new(*c),
    };
    match (unrepresentable, vr) {
        (None, _) if vx == vr => Ok(vr),
        (None, _) => Err(differ()),
        (Some(_), None) => Err(differ()),
        (Some(f), Some(e)) if e.field < f && vx == vr => Ok(vr),
        (Some(f), Some(e)) if e.field == f && r::config::grid(c.get(f)) == Err(e.reason) => Ok(vr),
        _ => Err(differ()),
    }
}
