//! The CSV files of `walk`, with the headers other tools rely on.

use crate::walk::record::Record;
use std::io;

/// Header of `samples.csv`.
pub const SAMPLES_HEADER: &str = "t,phase,support,com_x,com_y,com_vx,com_vy,yaw,zmp_x,zmp_y,left_x,left_y,left_z,left_yaw,right_x,right_y,right_z,right_yaw,zmp_real_x,zmp_real_y,zmp_margin,foot_gap";
/// Header of `footsteps.csv`.
pub const FOOTSTEPS_HEADER: &str = "cycle,foot,t_land,x,y,yaw";
/// Header of `cycles.csv`.
pub const CYCLES_HEADER: &str = "cycle,kind,t_start,forward,side,turn,start_x,start_y,start_vx,start_vy,yaw_start,yaw_end,end_x,end_y,end_vx,end_vy,left_x,left_y,left_yaw,right_x,right_y,right_yaw,limited";

/// Header of `joints.csv`: the time, then the twelve joint angles (rad)
/// in `gait_types::JOINT_COLUMNS` order.
pub fn joints_header() -> String {
    format!("t,{}", gait_types::JOINT_COLUMNS.join(","))
}

fn writer(header: &str) -> io::Result<csv::Writer<Vec<u8>>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(header.split(','))?;
    Ok(w)
}

fn finish(w: csv::Writer<Vec<u8>>) -> io::Result<Vec<u8>> {
    w.into_inner().map_err(|e| e.into_error())
}

fn num(v: f64) -> String {
    format!("{v:.9}")
}

/// The contents of `samples.csv`, `joints.csv`, `footsteps.csv` and
/// `cycles.csv`, with their names.
pub fn csv_files(rec: &Record) -> io::Result<Vec<(&'static str, Vec<u8>)>> {
    let mut files = Vec::new();
    let mut w = writer(SAMPLES_HEADER)?;
    for s in &rec.samples {
        let mut row = vec![
            num(rec.time(s.tick)),
            s.phase.name().into(),
            s.support.name().into(),
        ];
        for v in [
            s.com.position.x,
            s.com.position.y,
            s.com.velocity.x,
            s.com.velocity.y,
            s.yaw,
            s.zmp.x,
            s.zmp.y,
            s.left.position.x,
            s.left.position.y,
            s.left.z,
            s.left.yaw,
            s.right.position.x,
            s.right.position.y,
            s.right.z,
            s.right.yaw,
        ] {
            row.push(num(v));
        }
        let m = rec.walkability(s);
        for v in [m.zmp_real.x, m.zmp_real.y, m.zmp_margin, m.foot_gap] {
            row.push(num(v));
        }
        w.write_record(&row)?;
    }
    files.push(("samples.csv", finish(w)?));

    let mut w = writer(&joints_header())?;
    for s in &rec.samples {
        let mut row = vec![num(rec.time(s.tick))];
        row.extend(rec.pose(s).angles().map(num));
        w.write_record(&row)?;
    }
    files.push(("joints.csv", finish(w)?));

    let mut w = writer(FOOTSTEPS_HEADER)?;
    if let Some(first) = rec.samples.first() {
        for (foot, f) in [("left", first.left), ("right", first.right)] {
            w.write_record([
                "0".into(),
                foot.into(),
                num(rec.time(first.tick)),
                num(f.position.x),
                num(f.position.y),
                num(f.yaw),
            ])?;
        }
    }
    let t = rec.cycle_time;
    for (tick, p) in &rec.plans {
        let t0 = rec.time(*tick) + t;
        let mut stances = vec![("left", t0, p.left), ("right", t0 + t / 2.0, p.right)];
        if let Some(fl) = p.final_left {
            stances.push(("left", t0 + t, fl));
        }
        for (foot, when, pose) in stances {
            w.write_record([
                p.cycle.to_string(),
                foot.into(),
                num(when),
                num(pose.position.x),
                num(pose.position.y),
                num(pose.yaw),
            ])?;
        }
    }
    files.push(("footsteps.csv", finish(w)?));

    let mut w = writer(CYCLES_HEADER)?;
    for (tick, p) in &rec.plans {
        let kind = p.kind().name();
        let mut row = vec![p.cycle.to_string(), kind.into(), num(rec.time(*tick) + t)];
        for v in [
            p.command.forward,
            p.command.side,
            p.command.turn,
            p.start.position.x,
            p.start.position.y,
            p.start.velocity.x,
            p.start.velocity.y,
            p.yaw_start,
            p.yaw_end(),
            p.end.position.x,
            p.end.position.y,
            p.end.velocity.x,
            p.end.velocity.y,
            p.left.position.x,
            p.left.position.y,
            p.left.yaw,
            p.right.position.x,
            p.right.position.y,
            p.right.yaw,
        ] {
            row.push(num(v));
        }
        row.push(p.limits.to_string());
        w.write_record(&row)?;
    }
    files.push(("cycles.csv", finish(w)?));
    Ok(files)
}
