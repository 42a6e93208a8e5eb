//! Host timings of both engines: one plan, one tick, and the math
//! primitives. For comparing changes on one machine; the figures that
//! matter for firmware come from the targets.

use criterion::{criterion_group, criterion_main, Criterion};
use fixed::types::I16F16;
use std::hint::black_box;

fn walkers(c: &mut Criterion) {
    let gx = gait_fixed::Config::drake().validate().unwrap();
    let gr = xcheck::crosscheck::convert::config(&gx).validate().unwrap();
    let mut wx = gait_fixed::Walker::new(&gx);
    let mut wr = gait_f64::Walker::new(&gr);
    let q = I16F16::from_num;
    wx.command(gait_fixed::Command::new(q(0.15), q(0.02), q(0.4)))
        .unwrap();
    wr.command(gait_f64::Command::new(0.15, 0.02, 0.4)).unwrap();
    wx.start().unwrap();
    wr.start().unwrap();
    for _ in 0..200 {
        wx.tick();
        wr.tick();
    }
    let from_x = wx.planning_input().expect("200 ticks end a cycle");
    let from_r = xcheck::crosscheck::convert::cycle_start(&from_x);
    let target = wx.target();
    c.bench_function("fixed plan", |b| {
        b.iter(|| gait_fixed::plan_cycle(&gx, black_box(&from_x), target, false))
    });
    c.bench_function("f64 plan", |b| {
        b.iter(|| {
            gait_f64::plan_cycle(
                &gr,
                black_box(&from_r),
                gait_f64::Command::new(0.15, 0.02, 0.4),
                false,
            )
        })
    });
    c.bench_function("fixed tick", |b| b.iter(|| black_box(wx.tick())));
    c.bench_function("f64 tick", |b| b.iter(|| black_box(wr.tick())));
    c.bench_function("fixed validate", |b| {
        b.iter(|| black_box(gait_fixed::Config::drake()).validate())
    });
}

fn math(c: &mut Criterion) {
    let a = I16F16::from_bits(123_456);
    let k = I16F16::from_bits(-98_765);
    c.bench_function("Acc mul+round", |b| {
        b.iter(|| {
            gait_fixed::math::Acc::ZERO
                .mul(black_box(a), black_box(k))
                .round()
        })
    });
    c.bench_function("fixed crate wrapping_mul", |b| {
        b.iter(|| black_box(a).wrapping_mul(black_box(k)))
    });
    c.bench_function("Angle::sin_cos", |b| {
        b.iter(|| gait_fixed::Angle(black_box(0x1234_5678)).sin_cos())
    });
    c.bench_function("cordic::sin_cos", |b| {
        b.iter(|| cordic::sin_cos(black_box(I16F16::from_bits(77_000))))
    });
    let g = gait_fixed::Config::drake().validate().unwrap();
    let s = gait_fixed::ComState::default();
    let f = gait_fixed::Vec2::default();
    c.bench_function("pendulum::at (tables)", |b| {
        b.iter(|| gait_fixed::pendulum::at(&g, black_box(13), &s, &f, &f))
    });
}

criterion_group!(benches, walkers, math);
criterion_main!(benches);
