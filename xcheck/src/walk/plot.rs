//! `walk.svg` (top view, like Fig. 11), `timeline.svg` (Figs. 7-9) and
//! `joints.svg` (the legs' joint angles).

use crate::walk::record::Record;
use gait_f64::{zmp::foot_corners, Config, Limits, Vec2};
use plotters::prelude::*;

type Err = Box<dyn std::error::Error>;

const LEFT: RGBColor = RGBColor(31, 119, 180);
const RIGHT: RGBColor = RGBColor(214, 39, 40);
const COM: RGBColor = RGBColor(30, 30, 30);
const VELOCITY: RGBColor = RGBColor(44, 160, 44);
const HELD: RGBColor = RGBColor(255, 127, 14);
const REAL_ZMP: RGBColor = RGBColor(148, 103, 189);

fn bounds(points: impl Iterator<Item = Vec2>) -> (f64, f64, f64, f64) {
    let mut b = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for p in points {
        b = (b.0.min(p.x), b.1.max(p.x), b.2.min(p.y), b.3.max(p.y));
    }
    b
}

/// The top view: COM path, footprints, end-velocity arrows, as SVG text.
pub fn top_view(rec: &Record, config: &Config, title: &str) -> Result<String, Err> {
    let mut svg = String::new();
    top_view_into(rec, config, title, &mut svg)?;
    Ok(svg)
}

fn top_view_into(rec: &Record, config: &Config, title: &str, svg: &mut String) -> Result<(), Err> {
    let (w, h) = (1200u32, 900u32);
    let root = SVGBackend::with_string(svg, (w, h)).into_drawing_area();
    root.fill(&WHITE)?;
    let feet: Vec<_> = rec
        .plans
        .iter()
        .flat_map(|(_, p)| {
            [(true, p.left), (false, p.right)]
                .into_iter()
                .chain(p.final_left.map(|f| (true, f)))
        })
        .chain(rec.samples.first().map(|s| {
            (
                true,
                gait_f64::Pose {
                    position: s.left.position,
                    yaw: s.left.yaw,
                },
            )
        }))
        .chain(rec.samples.first().map(|s| {
            (
                false,
                gait_f64::Pose {
                    position: s.right.position,
                    yaw: s.right.yaw,
                },
            )
        }))
        .collect();
    let pad = config.foot_length;
    let (x0, x1, y0, y1) = bounds(
        rec.samples
            .iter()
            .map(|s| s.com.position)
            .chain(feet.iter().map(|f| f.1.position)),
    );
    let (x0, x1, y0, y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    // Equal scales on both axes: widen the narrower range.
    let (pw, ph) = (f64::from(w - 90), f64::from(h - 110));
    let scale = ((x1 - x0) / pw).max((y1 - y0) / ph);
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let (hx, hy) = (scale * pw / 2.0, scale * ph / 2.0);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d((cx - hx)..(cx + hx), (cy - hy)..(cy + hy))?;
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    for (is_left, pose) in &feet {
        let colour = if *is_left { LEFT } else { RIGHT };
        let mut c: Vec<(f64, f64)> = foot_corners(
            pose.position,
            pose.yaw,
            config.foot_length,
            config.foot_width,
        )
        .iter()
        .map(|p| (p.x, p.y))
        .collect();
        c.push(c[0]);
        chart.draw_series(std::iter::once(PathElement::new(c, colour.stroke_width(1))))?;
    }
    chart
        .draw_series(LineSeries::new(
            rec.samples
                .iter()
                .map(|s| (s.com.position.x, s.com.position.y)),
            COM.stroke_width(2),
        ))?
        .label("COM")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], COM.stroke_width(2)));
    chart
        .draw_series(std::iter::once(PathElement::new(vec![], LEFT)))?
        .label("left foot")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], LEFT.stroke_width(2)));
    chart
        .draw_series(std::iter::once(PathElement::new(vec![], RIGHT)))?
        .label("right foot")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RIGHT.stroke_width(2)));
    // End-velocity arrows, 0.3 s of travel long.
    let arrows = rec
        .plans
        .iter()
        .filter(|(_, p)| p.end_velocity.norm() > 0.0)
        .map(|(_, p)| {
            let a = p.end.position;
            let b = a + p.end_velocity * 0.3;
            let d = p.end_velocity * (0.3 * 0.2);
            let l = b - d.rotated(0.4);
            let r = b - d.rotated(-0.4);
            PathElement::new(
                vec![(a.x, a.y), (b.x, b.y), (l.x, l.y), (b.x, b.y), (r.x, r.y)],
                VELOCITY.stroke_width(1),
            )
        });
    // Where the planner did less than the command asked, to stay
    // walkable (orange), or found no walkable plan (red): a ring at the
    // COM where that cycle starts.
    let held = |unwalkable: bool| {
        let flag = if unwalkable {
            Limits::UNWALKABLE
        } else {
            Limits::WALKABILITY
        };
        rec.plans
            .iter()
            .filter(move |(_, p)| {
                p.limits.contains(flag) && (unwalkable || !p.limits.contains(Limits::UNWALKABLE))
            })
            .map(|(_, p)| (p.start.position.x, p.start.position.y))
            .collect::<Vec<_>>()
    };
    let ring = |colour: RGBColor| move |c: (f64, f64)| Circle::new(c, 6, colour.stroke_width(2));
    chart
        .draw_series(held(false).into_iter().map(ring(HELD)))?
        .label("cycle held back to stay walkable")
        .legend(|(x, y)| Circle::new((x + 10, y), 5, HELD.stroke_width(2)));
    chart
        .draw_series(held(true).into_iter().map(ring(RIGHT)))?
        .label("cycle with no walkable plan")
        .legend(|(x, y)| Circle::new((x + 10, y), 5, RIGHT.stroke_width(2)));
    chart
        .draw_series(arrows)?
        .label("end velocity (0.3 s)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], VELOCITY.stroke_width(2)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

/// One curve of a panel: its name, colour and what it reads off a sample.
type Curve<'a> = (&'a str, RGBColor, &'a dyn Fn(&gait_f64::Sample) -> f64);

fn panel(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    rec: &Record,
    title: &str,
    unit: &str,
    series: &[Curve],
) -> Result<(), Err> {
    let t1 = rec.samples.len() as f64 * rec.tick;
    let mut lo = f64::MAX;
    let mut hi = f64::MIN;
    for s in &rec.samples {
        for (_, _, f) in series {
            lo = lo.min(f(s));
            hi = hi.max(f(s));
        }
    }
    let m = ((hi - lo) * 0.08).max(1e-3);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t1, (lo - m)..(hi + m))?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc(unit)
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    for (name, colour, f) in series {
        let c = *colour;
        chart
            .draw_series(LineSeries::new(
                rec.samples.iter().map(|s| (rec.time(s.tick), f(s))),
                c.stroke_width(2),
            ))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

/// Lateral (world y) and forward (world x) COM, feet and real
/// (point-mass) ZMP against time (Figs. 7-8), the foot heights (Fig. 9),
/// and how far inside the support polygon the real ZMP is, against the
/// configured margin, as SVG text.
pub fn timeline(rec: &Record, title: &str) -> Result<String, Err> {
    let mut svg = String::new();
    timeline_into(rec, title, &mut svg)?;
    Ok(svg)
}

fn timeline_into(rec: &Record, title: &str, svg: &mut String) -> Result<(), Err> {
    let root = SVGBackend::with_string(svg, (1400, 1200)).into_drawing_area();
    root.fill(&WHITE)?;
    let (head, body) = root.split_vertically(40);
    head.titled(title, ("sans-serif", 22))?;
    let areas = body.split_evenly((4, 1));
    let real = |s: &gait_f64::Sample| rec.walkability(s).zmp_real;
    panel(
        &areas[0],
        rec,
        "lateral (Fig. 7)",
        "y (m)",
        &[
            ("COM", COM, &|s| s.com.position.y),
            ("left foot", LEFT, &|s| s.left.position.y),
            ("right foot", RIGHT, &|s| s.right.position.y),
            ("real ZMP", REAL_ZMP, &|s| real(s).y),
        ],
    )?;
    panel(
        &areas[1],
        rec,
        "forward (Fig. 8)",
        "x (m)",
        &[
            ("COM", COM, &|s| s.com.position.x),
            ("left foot", LEFT, &|s| s.left.position.x),
            ("right foot", RIGHT, &|s| s.right.position.x),
            ("real ZMP", REAL_ZMP, &|s| real(s).x),
        ],
    )?;
    let margin = rec.zmp_margin * 1e3;
    panel(
        &areas[3],
        rec,
        "real (point-mass) ZMP inside the support polygon",
        "mm",
        &[
            ("ZMP margin", REAL_ZMP, &|s| {
                rec.walkability(s).zmp_margin * 1e3
            }),
            ("zmp_margin", HELD, &|_| margin),
        ],
    )?;
    panel(
        &areas[2],
        rec,
        "foot height (Fig. 9)",
        "z (m)",
        &[
            ("left foot", LEFT, &|s| s.left.z),
            ("right foot", RIGHT, &|s| s.right.z),
        ],
    )?;
    root.present()?;
    Ok(())
}

/// The six joints' colours, from the hip down.
const JOINT_COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// The twelve joint angles of `Gait::pose` against time, one panel a leg,
/// and below them each joint's speed over its limit (the faster leg's,
/// tick to tick) with the limit's line at 1, as SVG text.
pub fn joints(rec: &Record, title: &str) -> Result<String, Err> {
    let mut svg = String::new();
    joints_into(rec, title, &mut svg)?;
    Ok(svg)
}

fn joints_into(rec: &Record, title: &str, svg: &mut String) -> Result<(), Err> {
    let root = SVGBackend::with_string(svg, (1400, 1250)).into_drawing_area();
    root.fill(&WHITE)?;
    let (head, body) = root.split_vertically(40);
    head.titled(title, ("sans-serif", 22))?;
    let areas = body.split_evenly((3, 1));
    for (leg, (area, side)) in areas.iter().zip(["left", "right"]).enumerate() {
        let angle = |k: usize| move |s: &gait_f64::Sample| rec.pose(s).angles()[6 * leg + k];
        let curves: Vec<_> = (0..6).map(angle).collect();
        let names = gait_types::Joint::ALL.map(|j| j.name());
        let series: Vec<Curve> = (0..6)
            .map(|k| {
                (
                    names[k],
                    JOINT_COLOURS[k],
                    &curves[k] as &dyn Fn(&gait_f64::Sample) -> f64,
                )
            })
            .collect();
        panel(area, rec, &format!("{side} leg"), "rad", &series)?;
    }
    let share =
        |k: usize| move |s: &gait_f64::Sample| rec.speed_share(s, k).max(rec.speed_share(s, k + 6));
    let shares: Vec<_> = (0..6).map(share).collect();
    let limit = |_: &gait_f64::Sample| 1.0;
    let names = gait_types::Joint::ALL.map(|j| j.name());
    let mut series: Vec<Curve> = (0..6)
        .map(|k| {
            (
                names[k],
                JOINT_COLOURS[k],
                &shares[k] as &dyn Fn(&gait_f64::Sample) -> f64,
            )
        })
        .collect();
    series.push(("limit", BLACK, &limit));
    panel(
        &areas[2],
        rec,
        "joint speed over its limit (the faster leg)",
        "share",
        &series,
    )?;
    root.present()?;
    Ok(())
}
