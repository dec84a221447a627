//! TNO/MF-Tyre property files (`.tir`) and the PAC2002 (MF-Tyre 5.2) Magic Formula tyre:
//! steady-state pure and combined slip forces and moments, cornering, slip and camber
//! stiffness, relaxation lengths and a first-order slip-relaxation state.
//!
//! - [`parse_tir`] reads a file's text (no IO here: the caller reads the file) into a
//!   [`TirFile`]: the [`Pac2002`] tyre in SI, the keys the file lacks
//!   ([`TirFile::absent`]) and the keys the model does not read ([`TirFile::unused`]), so
//!   that a caller can report both.
//! - [`Pac2002::evaluate`] gives the combined-slip [`Forces`] (`Fx`, `Fy`, `Mz`, `Mx`, `My`)
//!   at a [`SlipInput`], after clamping it into the file's validity ranges ([`Clamped`] says
//!   which inputs were); allocation-free. [`Pac2002::evaluate_planar`] gives only `Fx`, `Fy`,
//!   `Mz` ([`PlanarForces`]), the same numbers.
//! - [`Pac2002::cornering_stiffness`], [`Pac2002::camber_stiffness`],
//!   [`Pac2002::longitudinal_slip_stiffness`], [`Pac2002::friction_coefficients`] and the
//!   relaxation lengths give the linear-range quantities a vehicle model needs at a static
//!   load; [`RelaxedSlip`] is the state of the transient model (its module docs give the
//!   equations).
//!
//! # Equations
//!
//! Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. (2012), §4.3.2, equations (4.E1)–(4.E78),
//! with the PAC2002 coefficient set; every line of the source of [`Pac2002::evaluate`]'s
//! equations carries its number. The book prints the MF-Tyre 6.1 form; where PAC2002 differs
//! (its camber terms with `λγx`, `λγy`, `λγz`: (4.E13), (4.E23)–(4.E29), (4.E40),
//! (4.E42)–(4.E43), (4.E47); `pKy4 = 2` in (4.E25)) the code says "PAC2002 form". Not
//! modelled: inflation pressure (PAC2002 has none), turn slip (`ζ` = 1), speed-dependent
//! friction (`λμ* = λμ' = λμ`), reversed rolling (`sgn Vcx = +1`), the low-speed and
//! gyroscopic terms. The curvature factors are capped at 1 (`Ex, Ey, Et, Exα, Eyκ ≤ 1`), the
//! constraint the book writes beside each; the divisors of (4.E16), (4.E26) and (4.E39) carry
//! an `ε` of 1e-12, which changes no result at a real load.
//!
//! # Axes and signs
//!
//! Every input and output is in the tyre's TYDEX W axes (ISO-W), the axes `.tir` coefficients
//! are fitted in: origin at the contact centre, `x_W` forward along the line where the wheel
//! plane meets the road, `z_W` up along the road normal, `y_W = z_W × x_W` (to the left).
//! On a flat road these are the vehicle's ISO 8855 axes (x forward, y left, z up) turned
//! about z by the wheel's steer angle. The forces and moments are those of the road on the
//! tyre.
//!
//! | quantity | positive when | for an ordinary tyre |
//! |---|---|---|
//! | slip ratio `κ` | driving: the tread moves backwards faster than the wheel moves forwards (`κ = −Vsx/Vx`) | `Fx > 0`, `Kxκ > 0` |
//! | slip angle `α` | the contact centre moves towards `+y_W` (`tan α = Vcy/Vcx`, (4.E3)) | `Fy < 0`, `Kyα < 0`, `Mz > 0` (aligning) |
//! | inclination `γ` | the top of the wheel leans towards `−y_W` (right-handed about `x_W`) | `Fy < 0` (camber thrust towards the lean), `Kyγ < 0` |
//! | `Fx`, `Fy` | along `+x_W`, `+y_W` | |
//! | `Mx`, `My`, `Mz` | right-handed about `x_W`, `y_W`, `z_W` | `My < 0` rolling forwards (it resists the spin) |
//!
//! A vehicle model maps these onto each wheel: with `y_W` along vehicle +y, a left wheel's
//! ISO camber (top outboard, +y) is `−γ` and a right wheel's is `+γ`.
//!
//! # `TYRESIDE`
//!
//! The coefficients describe the tyre as measured on the side `TYRESIDE` names (absent: left).
//! [`Pac2002::evaluate`] always evaluates that tyre, unmirrored, as MF-Tyre and `MFeval`
//! report a property file. [`Pac2002::evaluate_mounted`] evaluates it mounted on a given
//! side: on the other side it is the mirror image in the wheel's x–z plane (`α → −α`,
//! `γ → −γ`; `Fy`, `Mz`, `Mx` change sign; `Fx`, `My` do not).
//!
//! # Supported files
//!
//! [`SUPPORTED_VERSIONS`]: `PROPERTY_FILE_FORMAT = 'PAC2002'`, or `FITTYP = 6` (MF-Tyre 5.2);
//! MF-Tyre 6.1/6.2 files (`FITTYP` 61, 62) are refused with an error naming the line. The
//! `[UNITS]` section is honoured: the dimensioned keys (radius, loads, angle ranges, speed)
//! are converted to SI; the Magic Formula coefficients are dimensionless by definition.
//!
//! # Missing coefficients
//!
//! Real PAC2002 files often omit the combined-slip, overturning and rolling-resistance
//! terms. An absent scaling factor (`L…`) is 1, any other absent coefficient 0 (as Chrono's
//! PAC2002 reader does), and [`TirFile::absent`] lists every such key. With every `RBX*`,
//! `RCX1`, `REX*`, `RHX1` absent the weight `Gxα` (4.E51) is 1, and with every `RBY*`, `RCY1`,
//! `REY*`, `RHY*` absent `Gyκ` (4.E59) is 1: combined slip then reduces neither force (the
//! resultant can exceed the friction ellipse). An absent `RVY*` removes the `κ`-induced side
//! force (4.E66); absent `QSX*` and `QSY*` make `Mx` and `My` zero. A file without the
//! coefficients the curves cannot do without (`PCX1`, `PDX1`, `PKX1`, `PCY1`, `PDY1`,
//! `PKY1`, `PKY2`), or without `FNOMIN`, `UNLOADED_RADIUS`, `LONGVL`, is refused. An absent
//! range bound does not clamp.
//!
//! # Example
//!
//! ```
//! let tir = "[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002'\nLONGVL = 16.7\n\
//!            [DIMENSION]\nUNLOADED_RADIUS = 0.3\n[VERTICAL]\nFNOMIN = 4000\n\
//!            [LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.6\nPDX1 = 1.0\nPKX1 = 20\n\
//!            [LATERAL_COEFFICIENTS]\nPCY1 = 1.3\nPDY1 = 1.0\nPKY1 = -15\nPKY2 = 2\n";
//! let file = kandc_tyre::parse_tir(tir)?;
//! let tyre = file.tyre;
//! // Kyα = PKY1 Fz0 sin(2 atan(1/2)) at Fz = Fz0 = 4000 N.
//! let k = -15.0 * 4000.0 * (2.0 * 0.5_f64.atan()).sin();
//! assert!((tyre.cornering_stiffness(4000.0, 0.0) - k).abs() < 1e-9 * k.abs());
//! let e = tyre.evaluate(&kandc_tyre::SlipInput {
//!     fz_n: 4000.0,
//!     slip_ratio: 0.0,
//!     slip_angle_rad: 0.02,
//!     camber_rad: 0.0,
//!     speed_m_per_s: 16.7,
//! })?;
//! assert!(e.forces.fy_n < 0.0); // positive slip angle, force towards `-y_W`
//! assert!(file.absent.contains(&"RBX1")); // no combined-slip terms: Gxα = 1
//! # Ok::<(), kandc_tyre::Error>(())
//! ```

mod coefficients;
mod error;
mod params;
mod planar;
mod relaxation;
mod steady;
mod stiffness;
pub mod tir;
mod trig;
mod units;

pub use coefficients::Coefficients;
pub use error::Error;
pub use params::{
    FileVersion, Limits, Pac2002, SUPPORTED_VERSIONS, TirFile, TyreSide, UnusedEntry, parse_tir,
};
pub use planar::PlanarForces;
pub use relaxation::RelaxedSlip;
pub use steady::{Clamped, Evaluation, Forces, SlipInput};
pub use tir::TirTable;
