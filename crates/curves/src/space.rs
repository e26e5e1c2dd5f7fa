//! The value spaces curves live in: a [`Scalar`] (f32 or f64) and a
//! [`VectorSpace`] over it (scalars, glam vectors, and quaternions seen as
//! 4-vectors).
//!
//! Every curve here is an affine combination of its control values
//! (`Σ wᵢ Pᵢ` with `Σ wᵢ = 1`, or differences of values for tangents), so
//! addition, subtraction and scaling are all they need; `dot` gives lengths
//! for centripetal parameterisation and arc length.

use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

use glam::{DVec2, DVec3, DVec4, Quat, Vec2, Vec3, Vec3A, Vec4};

/// A real number type: `f32` or `f64`.
///
/// ```
/// use doodle_curves::Scalar;
/// fn half<S: Scalar>(x: S) -> S { x * S::HALF }
/// assert_eq!(half(3.0_f32), 1.5);
/// assert_eq!(f64::from_f64(0.25).to_f64(), 0.25);
/// ```
pub trait Scalar:
    Copy
    + Debug
    + Default
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Send
    + Sync
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 1/2.
    const HALF: Self;
    /// Machine epsilon.
    const EPSILON: Self;
    /// Converts from f64 (rounding to nearest for f32).
    fn from_f64(x: f64) -> Self;
    /// Converts to f64 (exact).
    fn to_f64(self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// `self^e`.
    fn powf(self, e: Self) -> Self;
    /// Whether neither infinite nor NaN.
    fn is_finite(self) -> bool;
    /// The smaller (ignores a NaN operand, like `f32::min`).
    fn min(self, o: Self) -> Self;
    /// The larger (ignores a NaN operand, like `f32::max`).
    fn max(self, o: Self) -> Self;
    /// Truncates toward zero to an index; NaN and negatives give 0.
    fn to_index(self) -> usize;
    /// From a small integer.
    fn from_usize(n: usize) -> Self;
}

macro_rules! impl_scalar {
    ($t:ty) => {
        impl Scalar for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const HALF: Self = 0.5;
            const EPSILON: Self = <$t>::EPSILON;
            #[inline]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            #[inline]
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            #[inline]
            fn powf(self, e: Self) -> Self {
                <$t>::powf(self, e)
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline]
            fn min(self, o: Self) -> Self {
                <$t>::min(self, o)
            }
            #[inline]
            fn max(self, o: Self) -> Self {
                <$t>::max(self, o)
            }
            #[inline]
            fn to_index(self) -> usize {
                // `as` saturates and maps NaN to 0: exactly the clamp we want.
                self as usize
            }
            #[inline]
            fn from_usize(n: usize) -> Self {
                n as $t
            }
        }
    };
}
impl_scalar!(f32);
impl_scalar!(f64);

/// A real vector space: what every curve here interpolates.
///
/// ```
/// use glam::Vec2;
/// use doodle_curves::VectorSpace;
/// let m = Vec2::new(1.0, 2.0).lerp_to(Vec2::new(3.0, 6.0), 0.5);
/// assert_eq!(m, Vec2::new(2.0, 4.0));
/// assert_eq!(Vec2::new(3.0, 4.0).norm(), 5.0);
/// ```
pub trait VectorSpace:
    Copy
    + Debug
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<<Self as VectorSpace>::Scalar, Output = Self>
    + Send
    + Sync
    + 'static
{
    /// The field: f32 or f64.
    type Scalar: Scalar;
    /// The zero vector.
    const ZERO: Self;
    /// Euclidean inner product.
    fn dot(self, o: Self) -> Self::Scalar;
    /// Applies `f` to matching components (component-wise rules such as
    /// monotone tangent clamping).
    fn zip_with(self, o: Self, f: impl FnMut(Self::Scalar, Self::Scalar) -> Self::Scalar) -> Self;
    /// Whether every component is finite.
    fn is_finite_all(self) -> bool;

    /// Euclidean length `√(v·v)`.
    #[inline]
    fn norm(self) -> Self::Scalar {
        self.dot(self).sqrt()
    }
    /// `self + (o − self)·t`.
    #[inline]
    fn lerp_to(self, o: Self, t: Self::Scalar) -> Self {
        self + (o - self) * t
    }
}

macro_rules! impl_space_scalar {
    ($t:ty) => {
        impl VectorSpace for $t {
            type Scalar = $t;
            const ZERO: Self = 0.0;
            #[inline]
            fn dot(self, o: Self) -> $t {
                self * o
            }
            #[inline]
            fn zip_with(self, o: Self, mut f: impl FnMut($t, $t) -> $t) -> Self {
                f(self, o)
            }
            #[inline]
            fn is_finite_all(self) -> bool {
                self.is_finite()
            }
        }
    };
}
impl_space_scalar!(f32);
impl_space_scalar!(f64);

macro_rules! impl_space_glam {
    ($t:ty, $s:ty, $($c:ident),+) => {
        impl VectorSpace for $t {
            type Scalar = $s;
            const ZERO: Self = <$t>::ZERO;
            #[inline]
            fn dot(self, o: Self) -> $s {
                <$t>::dot(self, o)
            }
            #[inline]
            fn zip_with(self, o: Self, mut f: impl FnMut($s, $s) -> $s) -> Self {
                <$t>::new($(f(self.$c, o.$c)),+)
            }
            #[inline]
            fn is_finite_all(self) -> bool {
                self.is_finite()
            }
        }
    };
}
impl_space_glam!(Vec2, f32, x, y);
impl_space_glam!(Vec3, f32, x, y, z);
impl_space_glam!(Vec4, f32, x, y, z, w);
impl_space_glam!(DVec2, f64, x, y);
impl_space_glam!(DVec3, f64, x, y, z);
impl_space_glam!(DVec4, f64, x, y, z, w);

impl_space_glam!(Vec3A, f32, x, y, z);

/// Quaternions form a 4-dimensional real vector space; unit quaternions are
/// its sphere. Curves over `Quat` are component-wise and are normalised by
/// whoever needs a rotation (as glTF does for CUBICSPLINE rotations).
impl VectorSpace for Quat {
    type Scalar = f32;
    const ZERO: Self = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
    #[inline]
    fn dot(self, o: Self) -> f32 {
        Quat::dot(self, o)
    }
    #[inline]
    fn zip_with(self, o: Self, f: impl FnMut(f32, f32) -> f32) -> Self {
        Quat::from_vec4(Vec4::from(self).zip_with(Vec4::from(o), f))
    }
    #[inline]
    fn is_finite_all(self) -> bool {
        self.is_finite()
    }
}
