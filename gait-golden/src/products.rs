//! The product check of the firmware: the operands of the 64-bit
//! multiply-accumulate `gait_fixed::mac::mac` that the chips must compute
//! exactly as the host does (`M` lines: the high and low word of each sum).
//!
//! Two lists: the edges, where a routine that treats operands by their
//! width (the AVR one takes a shorter path when an operand's top byte only
//! repeats its sign) or sign could go wrong, every pair of them on a
//! non-zero accumulator; then the timed list, operands of every width,
//! each consecutive pair on a zero accumulator (the firmware also times
//! `TIMED` Q16.16 multiplies of these pairs).

/// Operand values at the edges of each width and sign.
pub const EDGES: [i32; 14] = [
    0,
    1,
    -1,
    0x7F,
    -0x80,
    0xFFFF,
    -0x1_0000,
    0x7F_FFFF,
    -0x80_0000,
    0x80_0000,
    -0x80_0001,
    0x1234_5678,
    i32::MAX,
    i32::MIN,
];

/// How many products the timed list has.
pub const TIMED: usize = 64;

/// The accumulator the edge pair (a, b) is added to: non-zero, with carries
/// to propagate, and far from the i64 ends.
pub const fn edge_accumulator(a: i32, b: i32) -> i64 {
    ((a as i64) << 31) ^ (b as i64) ^ 0x00FF_00FF_00FF_00FF
}

/// The timed operands: `TIMED + 1` values, eight edges then an LCG's
/// values of 16 to 32 bits (shifted right by 0-15); each product takes two
/// neighbours.
pub const fn timed_operands() -> [i32; TIMED + 1] {
    let edges = [
        i32::MIN,
        i32::MAX,
        -1,
        1,
        0x8000,
        -0x8000,
        0xFFFF,
        -0x1_0000,
    ];
    let mut v = [0i32; TIMED + 1];
    let mut x = gait_types::Lcg::new(0x2545_F491);
    let mut k = 0;
    while k < v.len() {
        x = x.step();
        v[k] = if k < edges.len() {
            edges[k]
        } else {
            (x.value() as i32) >> (x.value() % 16)
        };
        k += 1;
    }
    v
}
