//! The float type the reference is written in, and its `libm` functions:
//! `f64` in this crate, `f32` when built as `gait-f32` (the `f32`
//! feature), the peer an Arduino user would reach for (C's `float`). The
//! code is the same; only the type and these functions change, so the f64
//! answers are the f64 build's whatever the f32 build does.

/// The float type of every quantity.
#[cfg(not(feature = "f32"))]
pub type Real = f64;
/// The float type of every quantity.
#[cfg(feature = "f32")]
pub type Real = f32;

/// The constants of [`Real`].
#[cfg(feature = "f32")]
pub use core::f32::consts;
/// The constants of [`Real`].
#[cfg(not(feature = "f32"))]
pub use core::f64::consts;

/// Defines each function as `libm`'s f64 one, or its f32 one.
macro_rules! unary {
    ($($name:ident $name32:ident),* $(,)?) => {$(
        #[doc = concat!("`libm::", stringify!($name), "` in [`Real`].")]
        #[inline]
        pub fn $name(x: Real) -> Real {
            #[cfg(not(feature = "f32"))]
            return libm::$name(x);
            #[cfg(feature = "f32")]
            return libm::$name32(x);
        }
    )*};
}

macro_rules! binary {
    ($($name:ident $name32:ident),* $(,)?) => {$(
        #[doc = concat!("`libm::", stringify!($name), "` in [`Real`].")]
        #[inline]
        pub fn $name(x: Real, y: Real) -> Real {
            #[cfg(not(feature = "f32"))]
            return libm::$name(x, y);
            #[cfg(feature = "f32")]
            return libm::$name32(x, y);
        }
    )*};
}

unary!(
    acos acosf, asin asinf, atan atanf, cos cosf, cosh coshf, fabs fabsf,
    floor floorf, rint rintf, sin sinf, sinh sinhf, sqrt sqrtf, tan tanf,
);
binary!(atan2 atan2f, hypot hypotf, remainder remainderf);

/// `libm::sincos` in [`Real`]: (sin x, cos x).
#[inline]
pub fn sincos(x: Real) -> (Real, Real) {
    #[cfg(not(feature = "f32"))]
    return libm::sincos(x);
    #[cfg(feature = "f32")]
    return libm::sincosf(x);
}
