//! The state vector of the model and its layout.

use nalgebra::{Matrix3, Rotation3, SVector, Vector3};

/// Number of state variables.
pub const N_STATE: usize = 34;

/// Offsets of the state variables in [`State::x`].
pub(crate) mod ix {
    /// Earth-fixed position of the sprung mass's centre `x, y, z`, m.
    pub(crate) const POS: usize = 0;
    /// Euler angles (ZYX, ISO 8855) roll `φ`, pitch `θ`, yaw `ψ`, rad.
    pub(crate) const ANGLES: usize = 3;
    /// Body-frame velocity of the sprung mass's centre `u, v, w`, m/s.
    pub(crate) const VEL: usize = 6;
    /// Body-frame angular velocity `p, q, r`, rad/s.
    pub(crate) const OMEGA: usize = 9;
    /// Wheel travels `s_i`, m (positive in bump).
    pub(crate) const TRAVEL: usize = 12;
    /// Travel rates, m/s.
    pub(crate) const TRAVEL_RATE: usize = 16;
    /// Wheel spin rates, rad/s (positive rolling forwards).
    pub(crate) const SPIN: usize = 20;
    /// Relaxed slip ratios `κ'`.
    pub(crate) const KAPPA: usize = 24;
    /// Relaxed slip angles `α'`, rad.
    pub(crate) const ALPHA: usize = 28;
    /// Pinion angle, rad (the steering-wheel angle it corresponds to through a rigid column).
    pub(crate) const PINION: usize = 32;
    /// Pinion rate, rad/s.
    pub(crate) const PINION_RATE: usize = 33;
}

/// The state of the vehicle: body pose and velocities, wheel travels and spins, the tyres'
/// relaxed slips and the pinion. SI units, ISO 8855 axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// The raw vector (layout: the accessors below).
    pub x: SVector<f64, N_STATE>,
}

impl State {
    /// Earth-fixed position of the sprung mass's centre, m.
    #[must_use]
    pub fn position_m(&self) -> Vector3<f64> {
        self.x.fixed_rows::<3>(ix::POS).into_owned()
    }

    /// `(roll, pitch, yaw)`, rad: ZYX Euler angles of the body (ISO 8855; pitch positive nose
    /// down, roll positive right side down).
    #[must_use]
    pub fn angles_rad(&self) -> (f64, f64, f64) {
        (
            self.x[ix::ANGLES],
            self.x[ix::ANGLES + 1],
            self.x[ix::ANGLES + 2],
        )
    }

    /// Body-to-earth rotation `R = Rz(ψ) Ry(θ) Rx(φ)`.
    #[must_use]
    pub fn rotation(&self) -> Rotation3<f64> {
        self.attitude().rotation
    }

    /// The rotation of [`State::rotation`] with the sines and cosines of roll and pitch it
    /// is built from (the Euler-angle rates need them too): one sine and cosine per angle.
    pub(crate) fn attitude(&self) -> Attitude {
        let (phi, theta, psi) = self.angles_rad();
        // Roll and pitch are small angles (`small_angle::sin_cos`'s series), yaw is any.
        let (sr, cr) = crate::small_angle::sin_cos(phi);
        let (sp, cp) = crate::small_angle::sin_cos(theta);
        let (sy, cy) = psi.sin_cos();
        // R = Rz(ψ) Ry(θ) Rx(φ) written out, term for term as nalgebra's
        // `Rotation3::from_euler_angles` forms it (the same to rounding: roll's and pitch's
        // sines and cosines come from the series, within 2 ulp of the library's).
        let rotation = Rotation3::from_matrix_unchecked(Matrix3::new(
            cy * cp,
            cy * sp * sr - sy * cr,
            cy * sp * cr + sy * sr,
            sy * cp,
            sy * sp * sr + cy * cr,
            sy * sp * cr - cy * sr,
            -sp,
            cp * sr,
            cp * cr,
        ));
        Attitude {
            rotation,
            roll_sin_cos: (sr, cr),
            pitch_sin_cos: (sp, cp),
        }
    }

    /// Body-frame velocity of the sprung mass's centre, m/s.
    #[must_use]
    pub fn velocity_m_per_s(&self) -> Vector3<f64> {
        self.x.fixed_rows::<3>(ix::VEL).into_owned()
    }

    /// Body-frame angular velocity, rad/s.
    #[must_use]
    pub fn angular_velocity_rad_per_s(&self) -> Vector3<f64> {
        self.x.fixed_rows::<3>(ix::OMEGA).into_owned()
    }

    /// Wheel travel of corner `i`, m.
    #[must_use]
    pub fn travel_m(&self, i: usize) -> f64 {
        self.x[ix::TRAVEL + i]
    }

    /// Wheel travel rate of corner `i`, m/s.
    #[must_use]
    pub fn travel_rate_m_per_s(&self, i: usize) -> f64 {
        self.x[ix::TRAVEL_RATE + i]
    }

    /// Spin rate of wheel `i`, rad/s.
    #[must_use]
    pub fn spin_rad_per_s(&self, i: usize) -> f64 {
        self.x[ix::SPIN + i]
    }

    /// Pinion angle (as the steering-wheel angle of a rigid column), rad.
    #[must_use]
    pub fn pinion_rad(&self) -> f64 {
        self.x[ix::PINION]
    }

    /// Pinion rate, rad/s.
    #[must_use]
    pub fn pinion_rate_rad_per_s(&self) -> f64 {
        self.x[ix::PINION_RATE]
    }
}

/// The body's attitude: its rotation and the sines and cosines of roll and pitch.
pub(crate) struct Attitude {
    /// Body-to-earth rotation `R = Rz(ψ) Ry(θ) Rx(φ)`.
    pub(crate) rotation: Rotation3<f64>,
    /// `(sin φ, cos φ)` of the roll angle.
    pub(crate) roll_sin_cos: (f64, f64),
    /// `(sin θ, cos θ)` of the pitch angle.
    pub(crate) pitch_sin_cos: (f64, f64),
}
