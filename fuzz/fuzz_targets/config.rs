//! Any configuration values, as f64 bits: both engines give the same
//! verdict (the fixed engine on the values' Q16.16 points), a refusal names
//! its field, and an accepted configuration walks keeping its promises.
//! Nothing panics.
#![no_main]
use arbitrary::Arbitrary;
use gait_f64::Field;
use libfuzzer_sys::fuzz_target;

#[derive(Arbitrary, Debug)]
struct Input {
    values: [f64; Field::ALL.len()],
    /// Per field, whether its value is taken as drawn or scaled into the
    /// field's range (most raw f64 bits are far outside every range).
    raw: u64,
    half_split: bool,
    events: Vec<gait_fuzz::Event>,
}

fuzz_target!(|input: Input| {
    let mut c = gait_f64::Config::drake();
    for (k, f) in Field::ALL.into_iter().enumerate() {
        let v = input.values[k];
        let v = if input.raw & (1 << k) != 0 || !v.is_finite() {
            v
        } else {
            let (lo, hi) = f.range();
            let (lo, hi) = (lo.to_num::<f64>(), hi.to_num::<f64>());
            lo + (hi - lo) * (v.abs() % 1.0)
        };
        c.set(f, v);
    }
    c.yaw_split = if input.half_split {
        gait_f64::YawSplit::Half
    } else {
        gait_f64::YawSplit::Quarter
    };
    let verdict = xcheck::crosscheck::contract::verdict(&c).unwrap();
    match verdict {
        None => {
            let (q, _) = xcheck::crosscheck::contract::representable(&c);
            let g = q.validate().unwrap();
            let mut events = vec![gait_fuzz::Event::Start, gait_fuzz::Event::Ticks(200)];
            events.extend(input.events.iter().take(64).copied());
            gait_fuzz::drive(&g, &events);
        }
        Some(e) => assert!(e.to_string().starts_with(e.field.name())),
    }
});
