//! The time step: the classical fourth-order Runge–Kutta method for every state but the
//! steering column's pinion, whose linear part is integrated exactly (exponential time
//! differencing).
//!
//! # The method
//!
//! Every state but the pinion's follows the classical Runge–Kutta method (Hairer, Nørsett &
//! Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., 1993, §II.1, Table 1.2). The
//! pinion's angle and rate `y = (θ, θ̇)` obey `ẏ = L y + N`, with the column's linear part
//!
//! ```text
//! L = [ 0      1    ]        N = [ 0                              ]
//!     [ −k/I   −c/I ]            [ (k θsw + c θ̇sw + T_rack) / I ]
//! ```
//!
//! (`k`, `c` the column's stiffness and damping, `I` the steering inertia referred to the
//! pinion, `θsw` the steering-wheel angle held over the control period, `θ̇sw` its rate,
//! `T_rack` the road wheels' moment about their steering axes referred to the pinion). `L`
//! is the fastest mode of the vehicle (about 60 Hz, damping ratio 0.25, with the vehicle
//! crate's defaults) and it is linear, so it is integrated exactly, and only the rest `N`
//! (which changes at the vehicle's pace) is approximated: the fourth-order exponential
//! time-differencing method ETDRK4 of Cox & Matthews (*Exponential time differencing for
//! stiff systems*, J. Comput. Phys. 176, 2002, eqs. 26–29), with the stages
//!
//! ```text
//! a = E½ y + (h/2) φ1(Lh/2) N(u)
//! b = E½ y + (h/2) φ1(Lh/2) N(a)
//! c = E½ a + (h/2) φ1(Lh/2) (2 N(b) − N(u))
//! y⁺ = E y + h [ (φ1 − 3φ2 + 4φ3) N(u) + 2 (φ2 − 2φ3) (N(a) + N(b)) + (4φ3 − φ2) N(c) ]
//! ```
//!
//! `E = e^{Lh}`, `E½ = e^{Lh/2}`, `φk` the functions `φ0(z) = e^z`, `φk+1(z) = (φk(z) −
//! 1/k!)/z` of the matrix `Lh`. With `L = 0` these are the classical method's stages and
//! weights (`φ1 = 1`, `φ2 = 1/2`, `φ3 = 1/6`), so every other state's rows are that method
//! as written, evaluated at the same stage states. The method is exact for the column's
//! free and constant-forced motion (so the column's static twist is exact at any step) and
//! of fourth order in `N` (Cox & Matthews §2.3; the order test is in the crate's tests) in
//! the non-stiff sense: on stiff problems this scheme can fall to second order (Hochbruck &
//! Ostermann, SIAM J. Numer. Anal. 43, 2005), which here, with `|L h|` ≈ 1.9 at 5 ms, the
//! order test does not show.
//!
//! The `φk(Lh)` come once per run from one matrix exponential: for a 2×2 `A`, the 8×8 block
//! matrix `W = [[A, I, 0, 0], [0, 0, I, 0], [0, 0, 0, I], [0, 0, 0, 0]]` has `e^W` with the
//! top block row `[e^A, φ1(A), φ2(A), φ3(A)]` (Sidje, *Expokit*, ACM TOMS 24, 1998,
//! Theorem 1), and nalgebra's matrix exponential (scaling and squaring with a Padé
//! approximant) gives it to rounding for any step, which the closed forms `(e^z − 1 − z −
//! z²/2)/z³` do not for a small `Lh`.
//!
//! # The step
//!
//! Fixed, the controls held over each control period (a whole number of steps): the driver
//! samples at a fixed rate and holds its controls, so an adaptive method would have to restart
//! at every sample (its step-size control then buys nothing), and a fixed step makes every run
//! deterministic to the bit with no events to locate.
// The measured accuracy of the default step is in the module doc of `simulate`.

use nalgebra::{Matrix2, SMatrix, SVector, Vector2};

use crate::state::{N_STATE, ix};

/// The state vector.
type X = SVector<f64, N_STATE>;

/// The steering column's linear part `L` (module doc) and its exponential-integrator
/// coefficients at a step `h`: `e^{Lh/2}`, `(h/2) φ1(Lh/2)`, `e^{Lh}` and `h` times the
/// three weights of the final combination.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ColumnStep {
    l: Matrix2<f64>,
    h: f64,
    e_half: Matrix2<f64>,
    q_half: Matrix2<f64>,
    e_full: Matrix2<f64>,
    w_first: Matrix2<f64>,
    w_middle: Matrix2<f64>,
    w_last: Matrix2<f64>,
}

/// `[e^A, φ1(A), φ2(A), φ3(A)]` of a 2×2 matrix `A` (module doc: Sidje's block matrix).
pub(crate) fn phi_functions(a: &Matrix2<f64>) -> [Matrix2<f64>; 4] {
    let mut w = SMatrix::<f64, 8, 8>::zeros();
    w.fixed_view_mut::<2, 2>(0, 0).copy_from(a);
    for k in 0..3 {
        w.fixed_view_mut::<2, 2>(2 * k, 2 * k + 2)
            .copy_from(&Matrix2::identity());
    }
    let e = w.exp();
    std::array::from_fn(|k| e.fixed_view::<2, 2>(0, 2 * k).into_owned())
}

impl ColumnStep {
    /// The coefficients for a column of stiffness `k` (N m/rad), damping `c` (N m s/rad) and
    /// inertia `inertia` (kg m², > 0) at the step `h` (s, > 0).
    pub(crate) fn new(k: f64, c: f64, inertia: f64, h: f64) -> Self {
        let l = Matrix2::new(0.0, 1.0, -k / inertia, -c / inertia);
        let [e_half, p1_half, _, _] = phi_functions(&(l * (h / 2.0)));
        let [e_full, p1, p2, p3] = phi_functions(&(l * h));
        Self {
            l,
            h,
            e_half,
            q_half: p1_half * (h / 2.0),
            e_full,
            w_first: (p1 - p2 * 3.0 + p3 * 4.0) * h,
            w_middle: (p2 - p3 * 2.0) * (2.0 * h),
            w_last: (p3 * 4.0 - p2) * h,
        }
    }

    /// The pinion's rows of `x`.
    fn pinion(x: &X) -> Vector2<f64> {
        Vector2::new(x[ix::PINION], x[ix::PINION_RATE])
    }

    fn set_pinion(x: &mut X, y: &Vector2<f64>) {
        x[ix::PINION] = y.x;
        x[ix::PINION_RATE] = y.y;
    }

    /// The remainder `N` of a derivative `dx` at the state `x`: `dx` with `L y` taken from
    /// the pinion's rows (the other rows are `dx` itself).
    fn remainder(&self, x: &X, mut dx: X) -> X {
        let n = Self::pinion(&dx) - self.l * Self::pinion(x);
        Self::set_pinion(&mut dx, &n);
        dx
    }

    /// One step from `x` at time `t`: `f(state, time)` is the derivative.
    ///
    /// # Errors
    ///
    /// The first error of `f`.
    pub(crate) fn step<E>(
        &self,
        x: &X,
        t: f64,
        mut f: impl FnMut(&X, f64) -> Result<X, E>,
    ) -> Result<X, E> {
        let h = self.h;
        let y = Self::pinion(x);
        let ey_half = self.e_half * y;
        let k1 = self.remainder(x, f(x, t)?);
        let mut a = x + k1 * (h / 2.0);
        let ya = ey_half + self.q_half * Self::pinion(&k1);
        Self::set_pinion(&mut a, &ya);
        let k2 = self.remainder(&a, f(&a, t + h / 2.0)?);
        let mut b = x + k2 * (h / 2.0);
        Self::set_pinion(&mut b, &(ey_half + self.q_half * Self::pinion(&k2)));
        let k3 = self.remainder(&b, f(&b, t + h / 2.0)?);
        let mut c = x + k3 * h;
        let yc = self.e_half * ya + self.q_half * (Self::pinion(&k3) * 2.0 - Self::pinion(&k1));
        Self::set_pinion(&mut c, &yc);
        let k4 = self.remainder(&c, f(&c, t + h)?);
        let mut next = x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        let y_next = self.e_full * y
            + self.w_first * Self::pinion(&k1)
            + self.w_middle * (Self::pinion(&k2) + Self::pinion(&k3))
            + self.w_last * Self::pinion(&k4);
        Self::set_pinion(&mut next, &y_next);
        Ok(next)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phi_functions_match_the_eigenvalue_closed_form() {
        // A damped oscillator's L h at 60 Hz, ζ = 0.25, h = 5 ms, and at h = 0.1 ms (where the
        // closed forms lose digits, so the comparison there is looser). The independent
        // value: A = V diag(λ) V⁻¹ with the complex eigenvalues λ = −ζω ± iω√(1 − ζ²), each
        // φk(λ) from its closed form (e^λ − Σ_{j<k} λ^j/j!)/λ^k, and f(A) by Sylvester's
        // formula f(A) = [f(λ1)(A − λ2 I) − f(λ2)(A − λ1 I)] / (λ1 − λ2).
        use nalgebra::Complex;
        let (omega, zeta) = (2.0 * std::f64::consts::PI * 60.0, 0.25);
        for (h, tol) in [(5e-3, 1e-13), (1e-4, 1e-9)] {
            let l = Matrix2::new(0.0, 1.0, -omega * omega, -2.0 * zeta * omega) * h;
            let wd = omega * (1.0 - zeta * zeta).sqrt() * h;
            let l1 = Complex::new(-zeta * omega * h, wd);
            let l2 = l1.conj();
            let phi = |z: Complex<f64>, k: u32| {
                let mut s = z.exp();
                let mut fact = 1.0;
                for j in 0..k {
                    if j > 0 {
                        fact *= f64::from(j);
                    }
                    s -= z.powu(j) / fact;
                }
                s / z.powu(k)
            };
            let got = phi_functions(&l);
            for (k, g) in (0..4).zip(&got) {
                let (f1, f2) = (phi(l1, k), phi(l2, k));
                let lc = l.map(|v| Complex::new(v, 0.0));
                let id = Matrix2::<Complex<f64>>::identity();
                let want = ((lc - id * l2) * f1 - (lc - id * l1) * f2) / (l1 - l2);
                for (gv, wv) in g.iter().zip(want.iter()) {
                    assert!(
                        (gv - wv.re).abs() <= tol * (1.0 + wv.re.abs()) && wv.im.abs() < 1e-9,
                        "φ{k} at h = {h}: {gv} against {wv}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_forced_column_alone_is_integrated_exactly_at_any_step() {
        // Nothing but the column moving, from rest at θ = 0, at steps of 1, 5 and 20 ms, with
        // the damped oscillator's closed forms written out here with their own sines and
        // cosines (ω = √(k/I), ζ = c/(2√(k I)), ωd = ω√(1 − ζ²)):
        // - N constant (a steady steering-wheel angle θsw and rack torque T):
        //   θ = θeq (1 − e^{−ζωt} (cos ωd t + ζω/ωd sin ωd t)), θeq = θsw + T/k;
        // - a ramp θsw = r t (N linear in time, which the weights φ1 − 3φ2 + 4φ3, 2φ2 − 4φ3
        //   and 4φ3 − φ2 integrate exactly only if they are split right between the stages):
        //   θ = r t − (r/ωd) e^{−ζωt} sin ωd t (the particular solution r t, θ̇(0) = 0).
        let (k, c, inertia) = (1150.0_f64, 1.5_f64, 0.008_f64);
        let (theta_sw, torque, rate) = (0.3, 12.0, 2.0);
        let omega = (k / inertia).sqrt();
        let zeta = c / (2.0 * (k * inertia).sqrt());
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        let eq = theta_sw + torque / k;
        // 0.2 s at each step.
        for (h, n_end) in [(1e-3, 200), (5e-3, 40), (2e-2, 10)] {
            let step = ColumnStep::new(k, c, inertia, h);
            let constant = |x: &X, _t: f64| -> Result<X, ()> {
                let mut dx = X::zeros();
                dx[ix::PINION] = x[ix::PINION_RATE];
                dx[ix::PINION_RATE] =
                    (k * (theta_sw - x[ix::PINION]) - c * x[ix::PINION_RATE] + torque) / inertia;
                Ok(dx)
            };
            let ramp = |x: &X, t: f64| -> Result<X, ()> {
                let mut dx = X::zeros();
                dx[ix::PINION] = x[ix::PINION_RATE];
                dx[ix::PINION_RATE] =
                    (k * (rate * t - x[ix::PINION]) + c * (rate - x[ix::PINION_RATE])) / inertia;
                Ok(dx)
            };
            let (mut xc, mut xr) = (X::zeros(), X::zeros());
            for n in 1..=n_end {
                let t0 = f64::from(n - 1) * h;
                xc = step.step(&xc, t0, constant).unwrap();
                xr = step.step(&xr, t0, ramp).unwrap();
                let t = f64::from(n) * h;
                let decay = (-zeta * omega * t).exp();
                let want_c =
                    eq * (1.0 - decay * ((wd * t).cos() + zeta * omega / wd * (wd * t).sin()));
                let want_r = rate * t - rate / wd * decay * (wd * t).sin();
                assert!(
                    (xc[ix::PINION] - want_c).abs() < 1e-12 * eq,
                    "constant, h = {h}, t = {t}: {} against {want_c}",
                    xc[ix::PINION]
                );
                assert!(
                    (xr[ix::PINION] - want_r).abs() < 1e-12 * rate * 0.2,
                    "ramp, h = {h}, t = {t}: {} against {want_r}",
                    xr[ix::PINION]
                );
            }
        }
    }
}
