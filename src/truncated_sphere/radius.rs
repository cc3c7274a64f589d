//! Radius of the truncated sphere (Persson2015, Eqs. 7-13).
//!
//! Every function here works in units of the initial radius `R_p0`: a
//! contact distance is `rho_i = r_i / R_p0`, and `A`, `B`, `R` below are
//! `A / R_p0`, `B / R_p0^3` and `R / R_p0` of Persson2015. Eq. 7 is
//! homogeneous (`R ~ r`, `A ~ r`, `B ~ r^3`), so it has the same form in
//! these units: `2 (n_c - 2) R^3 - A R^2 + B = 0` with
//! `A = (3 + lambda) sum rho_i` (Eq. 8) and
//! `B = 4 + (1 + lambda) sum rho_i^3` (Eq. 9). All values are of order one,
//! which keeps `f32` accurate.
//!
//! Eq. 7 is the volume balance of a sphere of radius `R` cut by the planes
//! at `rho_i`: `(4/3) pi R^3` minus the caps equals the initial volume
//! `(4/3) pi`, with the extra volume reduction `lambda`. Adding a contact
//! with `rho = R` adds `2 R^3 - (3 + lambda) R^3 + (1 + lambda) R^3 = 0`
//! to Eq. 7, so a contact whose plane just touches the sphere does not
//! change `R`: contact onset is continuous.

use crate::real::Real;

/// `X = 54 (n_c - 2)^2 B / A^3` (Persson2015, below Eq. 11), dimensionless,
/// with `excess = n_c - 2`. `A = 0` gives `+inf` (the radius functions
/// treat it as `X >= 2`).
#[inline]
#[must_use]
pub fn cubic_parameter<T: Real>(excess: T, a: T, b: T) -> T {
    T::c(54.0) * excess * excess * b / (a * a * a)
}

/// The root `t = R / Y` of the reduced form `t^3 - 3 t^2 + 2 X = 0` of
/// Eq. 7 that Eq. 11 selects (`Y = A / (6 (n_c - 2))`), `0 <= t <= 2`.
///
/// Eq. 11 reads `t = 2 cos((arccos(X - 1) + pi) / 3) + 1`. This function
/// evaluates the identical value as `t = 2 sin^2(phi/6) + sqrt(3) sin(phi/3)`
/// with `phi = arccos(1 - X) = 2 atan2(sqrt(X/2), sqrt(1 - X/2))`: both
/// terms are non-negative, so there is no cancellation for small `X`, and
/// `phi` keeps full precision near `X = 0` and `X = 2` where `arccos`
/// loses it. (With `e = phi/3`: `2 cos(2pi/3 - e) + 1 = 1 - cos e +
/// sqrt(3) sin e`, and `1 - cos e = 2 sin^2(e/2)`.)
///
/// Domain `0 <= X <= 2` (three real roots). Outside it `X` is clamped:
/// `X <= 0` or NaN gives `t = 0`, `X >= 2` gives the double root `t = 2`.
#[inline]
#[must_use]
pub fn reduced_root<T: Real>(x: T) -> T {
    let half = if x > T::ZERO {
        (x * T::HALF).min(T::ONE)
    } else {
        T::ZERO
    };
    let phi = T::TWO * half.sqrt().atan2((T::ONE - half).sqrt());
    let s = (phi / T::c(6.0)).sin();
    T::TWO * s * s + T::c(3.0).sqrt() * (phi / T::c(3.0)).sin()
}

/// Truncated-sphere radius for `n_c >= 3` contacts, Eq. 11, in units of
/// `R_p0`: `R = Y t(X)` with `Y = A / (6 (n_c - 2))` and `t` from
/// [`reduced_root`]. `excess = n_c - 2 >= 1`, `a > 0`, `b > 0`.
///
/// This is the middle root of Eq. 7, the one continuous with `R = R_p0` at
/// first contact. It exists for `X <= 2`; beyond `X_c < 2` the model
/// extrapolates instead ([`Extrapolation`]). `X > 2` returns the value at
/// `X = 2`, `R = A / (3 (n_c - 2))`; `A = 0` returns 0.
#[inline]
#[must_use]
pub fn radius_closed_form<T: Real>(excess: T, a: T, b: T) -> T {
    a / (T::c(6.0) * excess) * reduced_root(cubic_parameter(excess, a, b))
}

/// Eq. 11 exactly as Persson2015 writes it,
/// `R = Y (2 cos((arccos(X - 1) + pi) / 3) + 1)`, with `X` clamped to
/// `[0, 2]`. Kept as the reference for [`radius_closed_form`].
#[must_use]
pub fn radius_eq11<T: Real>(excess: T, a: T, b: T) -> T {
    let x = cubic_parameter(excess, a, b).max(T::ZERO).min(T::TWO);
    let y = a / (T::c(6.0) * excess);
    y * (T::TWO * (((x - T::ONE).acos() + T::PI) / T::c(3.0)).cos() + T::ONE)
}

/// Radius for `n_c = 2`, Eq. 10: `R = sqrt(B / A)` (units of `R_p0`),
/// `a > 0`, `b > 0`.
#[inline]
#[must_use]
pub fn radius_two<T: Real>(a: T, b: T) -> T {
    (b / a).sqrt()
}

/// Radius for `n_c = 1` from Eq. 7 itself (`-2 R^3 - A R^2 + B = 0`, the
/// option [`super::SingleContactRadius::Cubic`]), units of `R_p0`,
/// `a >= 0`, `b > 0`. Persson2015 uses `R = R_p0` instead.
///
/// The positive root is unique. With `X = 54 B / A^3`, for `X >= 2`
/// (always the case for a contact that cuts the sphere) Cardano's formula
/// is written as `R = C + A^2 / (36 C) - A / 6`,
/// `C = cbrt(D) / 6`, `D = (54 B - A^3) + sqrt(54 B (54 B - 2 A^3))`,
/// which stays finite as `A -> 0` (`R -> cbrt(B/2)`); for `X < 2`,
/// `R = (A/6) (2 cos(arccos(X - 1) / 3) - 1)`.
#[must_use]
pub fn radius_single<T: Real>(a: T, b: T) -> T {
    let a3 = a * a * a;
    let b54 = T::c(54.0) * b;
    if b54 >= T::TWO * a3 {
        let d = (b54 - a3) + (b54 * (b54 - T::TWO * a3)).sqrt();
        let c = d.cbrt() / T::c(6.0);
        c + a * a / (T::c(36.0) * c) - a / T::c(6.0)
    } else {
        let q = (b54 / a3 - T::ONE).max(-T::ONE);
        a / T::c(6.0) * (T::TWO * (q.acos() / T::c(3.0)).cos() - T::ONE)
    }
}

/// Partial derivatives `(dR/dA, dR/dB)` of the root of Eq. 7 at
/// `(A, B, R)`, from the implicit function theorem (Persson2015, Eq. 13):
/// with `F = 2 m R^3 - A R^2 + B`, `dR/dA = R / (6 m R - 2 A)` and
/// `dR/dB = 1 / (R (2 A - 6 m R))`, `m = n_c - 2`. Units of `R_p0`
/// (`dR/dA` is dimensionless, `dR/dB` is per `R_p0^2`).
///
/// Finite while `R < A / (3 m)` (i.e. `t < 2`, `X < 2`); at the double
/// root they are infinite.
#[inline]
#[must_use]
pub fn implicit_derivatives<T: Real>(excess: T, a: T, radius: T) -> (T, T) {
    let denom = T::c(6.0) * excess * radius - T::TWO * a;
    (radius / denom, -T::ONE / (radius * denom))
}

/// Result of [`radius_newton`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonSolve<T> {
    /// The root (units of `R_p0`).
    pub radius: T,
    /// Newton steps taken.
    pub iterations: u32,
    /// `true` if the last step was below the tolerance. When `false`,
    /// `radius` is the closed form ([`radius_closed_form`]).
    pub converged: bool,
}

/// Newton iteration on Eq. 7 for `n_c >= 3` (units of `R_p0`), started
/// from `guess` (for instance the previous step's radius): an alternative
/// to [`radius_closed_form`] kept for comparison (see the benchmark in
/// `docs/TRUNCATED_SPHERE.md`).
///
/// Stops when a step is at most `tolerance * R` or after `max_iterations`
/// steps. Falls back to the closed form (and reports `converged = false`)
/// when the iteration leaves the branch (`dF/dR >= 0`, i.e. `t >= 2`),
/// produces a non-finite value, or does not converge in time.
#[must_use]
pub fn radius_newton<T: Real>(
    excess: T,
    a: T,
    b: T,
    guess: T,
    tolerance: T,
    max_iterations: u32,
) -> NewtonSolve<T> {
    let two_m = T::TWO * excess;
    let mut r = guess;
    let mut iterations = 0;
    while iterations < max_iterations {
        let f = (two_m * r - a) * r * r + b;
        let df = (T::c(3.0) * two_m * r - T::TWO * a) * r;
        if df >= T::ZERO || !df.is_finite() {
            break;
        }
        let step = f / df;
        r -= step;
        iterations += 1;
        if !r.is_finite() {
            break;
        }
        if step.abs() <= tolerance * r.abs() {
            return NewtonSolve {
                radius: r,
                iterations,
                converged: true,
            };
        }
    }
    NewtonSolve {
        radius: radius_closed_form(excess, a, b),
        iterations,
        converged: false,
    }
}

/// The linear extrapolation of `R` past `X_c`, Eq. 13, in units of `R_p0`:
/// `R = R_c + (dR/dA)_c (A - A_c) + (dR/dB)_c (B - B_c)`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Extrapolation<T> {
    /// `A_c` (units of `R_p0`).
    pub a_c: T,
    /// `B_c` (units of `R_p0^3`).
    pub b_c: T,
    /// `R_c` (units of `R_p0`).
    pub radius_c: T,
    /// `(dR/dA)_c` (dimensionless, negative).
    pub dr_da: T,
    /// `(dR/dB)_c` (per `R_p0^2`, positive).
    pub dr_db: T,
}

impl<T: Real> Extrapolation<T> {
    /// The base point on `X = X_c` with the given `A`: `B_c = X_c A^3 /
    /// (54 m^2)`, `R_c = t_c A / (6 m)`, and the derivatives of
    /// [`implicit_derivatives`] there, which at `t = t_c` reduce to
    /// `dR/dA = t_c / (6 m (t_c - 2))` and
    /// `dR/dB = 6 m / (A^2 t_c (2 - t_c))`. `t_c` and `X_c` come from the
    /// prepared parameters ([`super::Params::t_c`], [`super::Params::x_c`]).
    ///
    /// The per-particle pass gives the `A` of the crossing of `X = X_c`
    /// itself, interpolated within the step that crosses (see
    /// `docs/TRUNCATED_SPHERE.md`, "What the per-particle pass does"), so
    /// the base point does not depend on the step's overshoot, and `R`
    /// stays continuous and smooth across the switch (the cubic and its
    /// extrapolation share value and slope at the base point). Any `A > 0`
    /// gives a finite base point.
    #[must_use]
    pub fn at_limit(excess: T, a: T, x_c: T, t_c: T) -> Self {
        let six_m = T::c(6.0) * excess;
        Self {
            a_c: a,
            b_c: x_c * a * a * a / (T::c(54.0) * excess * excess),
            radius_c: t_c * a / six_m,
            dr_da: t_c / (six_m * (t_c - T::TWO)),
            dr_db: six_m / (a * a * t_c * (T::TWO - t_c)),
        }
    }

    /// Extrapolated radius (Eq. 13) for the current `A`, `B`; may be
    /// negative far outside the model's range (the pass clamps at 0).
    #[inline]
    #[must_use]
    pub fn radius(&self, a: T, b: T) -> T {
        self.radius_c + self.dr_da * (a - self.a_c) + self.dr_db * (b - self.b_c)
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;

    /// Relative residual of Eq. 7.
    fn residual(m: f64, a: f64, b: f64, r: f64) -> f64 {
        let terms = [2.0 * m * r * r * r, a * r * r, b];
        (terms[0] - terms[1] + terms[2]).abs() / (terms[0] + terms[1] + terms[2])
    }

    fn sums(lambda: f64, rho: &[f64]) -> (f64, f64) {
        let s1: f64 = rho.iter().sum();
        let s3: f64 = rho.iter().map(|r| r * r * r).sum();
        ((3.0 + lambda) * s1, 4.0 + (1.0 + lambda) * s3)
    }

    #[test]
    fn closed_form_satisfies_eq7_to_1e12() {
        // Hydrostatic and irregular sets over the whole branch X in (0, 2].
        let lambda = 0.1154297;
        let mut worst = 0.0f64;
        for n in 3..=32usize {
            for k in 0..200 {
                let spread = (k % 7) as f64 * 0.02;
                let base = 1.0 - 0.3 * k as f64 / 200.0;
                let rho: std::vec::Vec<f64> =
                    (0..n).map(|i| base - spread * (i % 3) as f64).collect();
                let (a, b) = sums(lambda, &rho);
                let m = (n - 2) as f64;
                if cubic_parameter(m, a, b) > 2.0 {
                    continue;
                }
                let r = radius_closed_form(m, a, b);
                worst = worst.max(residual(m, a, b, r));
            }
        }
        assert!(worst < 1e-12, "worst residual {worst:e}");
    }

    #[test]
    fn closed_form_equals_eq11_as_written() {
        for i in 1..2000 {
            let x = i as f64 * 1e-3;
            // A chosen so that Y = 1: R = t.
            let m = 4.0;
            let a = 24.0;
            let b = x * a * a * a / (54.0 * m * m);
            let ours = radius_closed_form(m, a, b);
            let eq11 = radius_eq11(m, a, b);
            assert!(
                (ours - eq11).abs() < 1e-12 * (1.0 + 1.0 / (2.0 - x).sqrt()),
                "X = {x}"
            );
            let t = ours;
            assert!((t * t * t - 3.0 * t * t + 2.0 * x).abs() < 1e-14);
        }
    }

    #[test]
    fn reduced_root_edges() {
        assert_eq!(reduced_root(0.0f64), 0.0);
        assert_eq!(reduced_root(-1.0f64), 0.0);
        assert_eq!(reduced_root(f64::NAN), 0.0);
        assert!((reduced_root(2.0f64) - 2.0).abs() < 1e-15);
        assert!((reduced_root(7.0f64) - 2.0).abs() < 1e-15);
        // Just below 2: t = 2 - sqrt(2 (2 - X) / 3) to leading order.
        // (next term: relative u / 6 with u = 2 - t; the rounding of 2 - d
        // adds 1e-4 relative at d = 1e-12).
        for &d in &[1e-4f64, 1e-8, 1e-12] {
            let t = reduced_root(2.0 - d);
            assert!(t < 2.0 && t.is_finite());
            assert!((t * t * t - 3.0 * t * t + 2.0 * (2.0 - d)).abs() < 1e-14);
            assert!(((2.0 - t) / (2.0 * d / 3.0).sqrt() - 1.0).abs() < d.sqrt() + 3e-4);
        }
        // Small X: t = sqrt(2 X / 3) to leading order, full relative precision.
        let x = 1e-20f64;
        assert!((reduced_root(x) / (2.0 * x / 3.0).sqrt() - 1.0).abs() < 1e-9);
        // f32 too.
        for i in 1..200 {
            let x = i as f64 * 0.01;
            let t64 = reduced_root(x);
            let t32 = reduced_root(x as f32) as f64;
            assert!((t64 - t32).abs() < 4e-7 * (1.0 + 1.0 / (2.0 - x).max(1e-3).sqrt()));
        }
    }

    #[test]
    fn first_contact_gives_the_initial_radius() {
        // All n contacts just touching (rho = 1): R = 1 for every n.
        for n in 2..=32usize {
            let rho = std::vec![1.0; n];
            let (a, b) = sums(0.05, &rho);
            let r = if n == 2 {
                radius_two(a, b)
            } else {
                radius_closed_form((n - 2) as f64, a, b)
            };
            assert!((r - 1.0).abs() < 1e-13, "n = {n}: {r}");
        }
        let (a, b) = sums(0.05, &[1.0]);
        assert!((radius_single(a, b) - 1.0).abs() < 1e-14);
    }

    #[test]
    fn touching_contact_leaves_radius_unchanged() {
        // n -> n + 1 with the new plane at rho = R: R is unchanged (Eq. 7).
        let lambda = 0.0157;
        let mut rho = std::vec![0.97];
        for n in 1..12usize {
            let (a, b) = sums(lambda, &rho);
            let r = match n {
                1 => radius_single(a, b),
                2 => radius_two(a, b),
                _ => radius_closed_form((n - 2) as f64, a, b),
            };
            let mut more = rho.clone();
            more.push(r);
            let (a2, b2) = sums(lambda, &more);
            let r2 = if n + 1 == 2 {
                radius_two(a2, b2)
            } else {
                radius_closed_form((n - 1) as f64, a2, b2)
            };
            let x = cubic_parameter((n - 1) as f64, a2, b2);
            assert!(x < 2.0, "n = {n}: past the branch, X = {x}");
            assert!((r2 - r).abs() < 1e-13, "n = {n}: {r} -> {r2}");
            rho.push(0.97 - 0.003 * n as f64);
        }
    }

    #[test]
    fn single_contact_root_both_branches() {
        for &(a, b) in &[
            (3.0, 5.0),
            (2.7, 4.7),
            (1e-3, 4.0),
            (0.0, 4.0),
            (30.0, 10.0),
            (60.0, 5.0),
        ] {
            let r = radius_single(a, b);
            let f = -2.0 * r * r * r - a * r * r + b;
            assert!(
                r > 0.0 && f.abs() < 1e-13 * (b + a * r * r),
                "a = {a}: {r}, {f}"
            );
        }
        assert!((radius_single(0.0f32, 4.0) - 2f32.powf(1.0 / 3.0)).abs() < 1e-6);
    }

    #[test]
    fn extrapolation_meets_the_cubic_in_value_and_slope() {
        let lambda = 0.1154297f64;
        let x_c = crate::truncated_sphere::params::validity_limit(lambda);
        let t_c = 4.0 * core::f64::consts::SQRT_2 / (3.0 + lambda);
        // An irregular set of 8 contacts, scaled onto X = X_c.
        let m = 6.0;
        let a = 22.0;
        let e = Extrapolation::at_limit(m, a, x_c, t_c);
        assert!((cubic_parameter(m, a, e.b_c) - x_c).abs() < 1e-14);
        let cubic = radius_closed_form(m, a, e.b_c);
        assert!((e.radius(a, e.b_c) / cubic - 1.0).abs() < 1e-14);
        // Slopes against the implicit-function derivatives and finite differences.
        let (da, db) = implicit_derivatives(m, a, cubic);
        assert!((da / e.dr_da - 1.0).abs() < 1e-12);
        assert!((db / e.dr_db - 1.0).abs() < 1e-12);
        let h = 1e-6;
        let fd_a =
            (radius_closed_form(m, a + h, e.b_c) - radius_closed_form(m, a - h, e.b_c)) / (2.0 * h);
        let fd_b =
            (radius_closed_form(m, a, e.b_c + h) - radius_closed_form(m, a, e.b_c - h)) / (2.0 * h);
        assert!((fd_a / e.dr_da - 1.0).abs() < 1e-6);
        assert!((fd_b / e.dr_db - 1.0).abs() < 1e-6);
        // Second-order agreement near the base point.
        for &d in &[1e-2, 1e-3, 1e-4] {
            let gap = (radius_closed_form(m, a, e.b_c + d) - e.radius(a, e.b_c + d)).abs();
            assert!(gap < 50.0 * d * d, "d = {d}: gap {gap:e}");
        }
    }

    #[test]
    fn newton_converges_from_a_warm_start() {
        let lambda = 0.0157;
        let (a, b) = sums(lambda, &[0.9; 6]);
        let exact = radius_closed_form(4.0, a, b);
        let s = radius_newton(4.0, a, b, exact * 1.001, 1e-14, 20);
        assert!(s.converged && s.iterations <= 4);
        assert!((s.radius / exact - 1.0).abs() < 1e-14);
        // A guess beyond the double root leaves the branch: closed-form fallback.
        let s = radius_newton(4.0, a, b, 10.0, 1e-14, 20);
        assert!(!s.converged);
        assert_eq!(s.radius, exact);
    }
}
