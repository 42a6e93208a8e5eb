//! Writes the seed corpora: the golden scenarios as `commands` inputs and
//! the example scenario files as `scenario` inputs.
use fixed::types::I16F16;
use gait_fuzz::{encode, Event};
use std::path::Path;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = root.join("corpus/commands");
    std::fs::create_dir_all(&dir).unwrap();
    for s in &gait_golden::SCENARIOS {
        let mut bytes = Vec::new();
        for seg in s.segments {
            let [f, sd, t] = seg.command.map(I16F16::from_bits);
            encode(&Event::Command(f, sd, t), &mut bytes);
            match seg.action {
                gait_golden::Action::Start => encode(&Event::Start, &mut bytes),
                gait_golden::Action::Stop => encode(&Event::Stop, &mut bytes),
                gait_golden::Action::Walk => {}
            }
            let mut left = seg.ticks;
            while left > 0 {
                let n = left.min(255);
                encode(&Event::Ticks(n as u8), &mut bytes);
                left -= n;
            }
        }
        std::fs::write(dir.join(s.name), bytes).unwrap();
    }
    let dir = root.join("corpus/scenario");
    std::fs::create_dir_all(&dir).unwrap();
    for e in std::fs::read_dir(root.join("../xcheck/scenarios")).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, dir.join(p.file_name().unwrap())).unwrap();
    }
}
