//! Stiffnesses, friction coefficients and relaxation lengths at a load: the quantities a
//! vehicle model takes from the tyre (cornering and camber stiffness at the static load, the
//! relaxation lengths of a transient model). None clamps its load into the validity range:
//! the caller chooses it. Signs are those of the TYDEX W axes (crate docs).

use crate::params::Pac2002;

impl Pac2002 {
    /// `Fz0' = λFz0 Fz0` (4.E1) and `dfz = (Fz − Fz0')/Fz0'` (4.E2a).
    fn load_terms(&self, fz_n: f64) -> (f64, f64) {
        let fz0p = self.coefficients.lfzo * self.nominal_load_n;
        (fz0p, (fz_n - fz0p) / fz0p)
    }

    /// Cornering stiffness at `γy = γ* λγy` (4.E25, PAC2002 form: `pKy4 = 2`, no `pKy5`, no
    /// pressure term): `Kyα = pKy1 Fz0' sin[2 arctan{Fz/(pKy2 Fz0')}] (1 − pKy3 |γy|) λKy`,
    /// with `sin(2 arctan u) = 2u/(1 + u²)`.
    pub(crate) fn cornering_stiffness_at(&self, fz_n: f64, gamma_y: f64) -> f64 {
        let p = &self.coefficients;
        let (fz0p, _) = self.load_terms(fz_n);
        let u = fz_n / (p.pky2 * fz0p);
        p.pky1 * fz0p * (2.0 * u / (1.0 + u * u)) * (1.0 - p.pky3 * gamma_y.abs()) * p.lky
    }

    /// Cornering stiffness `Kyα = ∂Fy/∂α` at `αy = 0` (4.E25, PAC2002 form), N/rad, at load
    /// `fz_n` (N, ≥ 0) and camber `camber_rad`. Negative for an ordinary tyre in TYDEX W axes
    /// (a positive slip angle gives a negative lateral force); a vehicle model that counts
    /// cornering stiffness positive takes `-cornering_stiffness`.
    #[must_use]
    pub fn cornering_stiffness(&self, fz_n: f64, camber_rad: f64) -> f64 {
        self.cornering_stiffness_at(fz_n, camber_rad.sin() * self.coefficients.lgay)
    }

    /// Longitudinal slip stiffness `Kxκ = ∂Fx/∂κ` at `κx = 0` (4.E15, no pressure term):
    /// `Fz (pKx1 + pKx2 dfz) exp(pKx3 dfz) λKx`, N per unit slip ratio, at load `fz_n` (N).
    /// Positive for an ordinary tyre (driving slip gives a forward force).
    #[must_use]
    pub fn longitudinal_slip_stiffness(&self, fz_n: f64) -> f64 {
        let p = &self.coefficients;
        let (_, dfz) = self.load_terms(fz_n);
        fz_n * (p.pkx1 + p.pkx2 * dfz) * (p.pkx3 * dfz).exp() * p.lkx
    }

    /// Camber stiffness `Kyγ = ∂Fy/∂γ` at `α = 0`, `γ = 0` in the linear range, N/rad, at
    /// load `fz_n` (N): the camber parts of the horizontal shift (4.E27) and vertical shift
    /// (4.E28) of the PAC2002 lateral force, `Kyγ = Kyα pHy3 λγy + Fz (pVy3 + pVy4 dfz) λγy
    /// λμy`. Negative for an ordinary tyre in TYDEX W axes: a positive inclination (top
    /// towards `−y_W`) pushes towards `−y_W`.
    #[must_use]
    pub fn camber_stiffness(&self, fz_n: f64) -> f64 {
        let p = &self.coefficients;
        let (_, dfz) = self.load_terms(fz_n);
        let kya = self.cornering_stiffness_at(fz_n, 0.0);
        kya * p.phy3 * p.lgay + fz_n * (p.pvy3 + p.pvy4 * dfz) * p.lgay * p.lmuy
    }

    /// Peak friction coefficients `(μx, μy)` of pure slip (4.E13, 4.E23, PAC2002 camber form
    /// with `γx = γ* λγx`, `γy = γ* λγy`), 1, at load `fz_n` (N) and camber `camber_rad`.
    /// The peak forces are `Dx = μx Fz` (4.E12) and `Dy = μy Fz` (4.E22).
    #[must_use]
    pub fn friction_coefficients(&self, fz_n: f64, camber_rad: f64) -> (f64, f64) {
        let p = &self.coefficients;
        let (_, dfz) = self.load_terms(fz_n);
        let g = camber_rad.sin();
        let (gx, gy) = (g * p.lgax, g * p.lgay);
        (
            (p.pdx1 + p.pdx2 * dfz) * (1.0 - p.pdx3 * gx * gx) * p.lmux,
            (p.pdy1 + p.pdy2 * dfz) * (1.0 - p.pdy3 * gy * gy) * p.lmuy,
        )
    }

    /// Longitudinal relaxation length `σκ`, m, at load `fz_n` (N), PAC2002 (MF-Tyre 5.2):
    /// `σκ = Fz (pTx1 + pTx2 dfz) exp(−pTx3 dfz) (R0/Fz0) λσκ` (`λσκ` = `LSGKP`).
    #[must_use]
    pub fn longitudinal_relaxation_length(&self, fz_n: f64) -> f64 {
        let p = &self.coefficients;
        let (_, dfz) = self.load_terms(fz_n);
        fz_n * (p.ptx1 + p.ptx2 * dfz)
            * (-p.ptx3 * dfz).exp()
            * (self.unloaded_radius_m / self.nominal_load_n)
            * p.lsgkp
    }

    /// Lateral relaxation length `σα`, m, at load `fz_n` (N) and camber `camber_rad`, PAC2002
    /// (MF-Tyre 5.2): `σα = pTy1 sin[2 arctan{Fz/(pTy2 Fz0 λFz0)}] (1 − pKy3 |γy|) R0 λFz0
    /// λσα` (`λσα` = `LSGAL`), with `sin(2 arctan u) = 2u/(1 + u²)` and `γy = γ* λγy`.
    #[must_use]
    pub fn lateral_relaxation_length(&self, fz_n: f64, camber_rad: f64) -> f64 {
        let p = &self.coefficients;
        let (fz0p, _) = self.load_terms(fz_n);
        if p.pty2 == 0.0 {
            return 0.0;
        }
        let u = fz_n / (p.pty2 * fz0p);
        let gy = camber_rad.sin() * p.lgay;
        p.pty1
            * (2.0 * u / (1.0 + u * u))
            * (1.0 - p.pky3 * gy.abs())
            * self.unloaded_radius_m
            * p.lfzo
            * p.lsgal
    }
}
