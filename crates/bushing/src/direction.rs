//! The six directions of a bushing and its diagonal stiffness in the bush frame.
//!
//! The bush frame: local x is the bush axis (axial), local y and z are radial; rx is torsion
//! about the axis, ry and rz are conical (tilting) rotations. The paper (Gao & Wu 2021, eqs
//! 43–44 and 58–59) calls these stiffnesses `k_tx, k_ty, k_tz` (translational) and
//! `k_rx, k_ry, k_rz` (rotational); its sensitivity tables (Table 2) use `K_x … K_tz`.

use serde::{Deserialize, Serialize};

use crate::{BushStiffness, Error};

/// One of the six directions of a bushing, in the bush frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// Translation along the bush axis (axial); the paper's `K_x`.
    X,
    /// Translation along local y (radial); the paper's `K_y`.
    Y,
    /// Translation along local z (radial); the paper's `K_z`.
    Z,
    /// Rotation about the bush axis (torsion); the paper's `K_tx`.
    Rx,
    /// Rotation about local y (conical, tilting); the paper's `K_ty`.
    Ry,
    /// Rotation about local z (conical, tilting); the paper's `K_tz`.
    Rz,
}

impl Direction {
    /// All six directions in matrix order (x, y, z, rx, ry, rz).
    pub const ALL: [Direction; 6] = [
        Direction::X,
        Direction::Y,
        Direction::Z,
        Direction::Rx,
        Direction::Ry,
        Direction::Rz,
    ];

    /// Index 0..6 of this direction in a 6-vector `[translation; rotation]`.
    #[must_use]
    pub const fn index(self) -> usize {
        match self {
            Direction::X => 0,
            Direction::Y => 1,
            Direction::Z => 2,
            Direction::Rx => 3,
            Direction::Ry => 4,
            Direction::Rz => 5,
        }
    }

    /// Short name as in the paper's Table 2: `x`, `y`, `z`, `tx`, `ty`, `tz`.
    #[must_use]
    pub const fn short_name(self) -> &'static str {
        match self {
            Direction::X => "x",
            Direction::Y => "y",
            Direction::Z => "z",
            Direction::Rx => "tx",
            Direction::Ry => "ty",
            Direction::Rz => "tz",
        }
    }

    /// True for the three rotational directions (stiffness in N·m/rad).
    #[must_use]
    pub const fn is_rotational(self) -> bool {
        matches!(self, Direction::Rx | Direction::Ry | Direction::Rz)
    }

    /// Unit of a stiffness in this direction: `N/m` or `N·m/rad`.
    #[must_use]
    pub const fn stiffness_unit(self) -> &'static str {
        if self.is_rotational() {
            "N·m/rad"
        } else {
            "N/m"
        }
    }
}

impl std::fmt::Display for Direction {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.short_name())
    }
}

/// Diagonal stiffness of a bushing in its own frame: the paper's
/// `K_St^l = diag(k_tx, k_ty, k_tz)` and `K_Sr^l = diag(k_rx, k_ry, k_rz)` (eq 44).
///
/// Field names are those of the vehicle file's explicit `stiffness = { … }` form.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LocalStiffness {
    /// Along the bush axis (axial). Unit N/m; typical 1e5–1e7.
    pub x_n_per_m: f64,
    /// Along local y (radial). Unit N/m; typical 1e6–1e8.
    pub y_n_per_m: f64,
    /// Along local z (radial). Unit N/m; typical 1e6–1e8.
    pub z_n_per_m: f64,
    /// About the bush axis (torsion). Unit N·m/rad; typical 10–1000.
    pub rx_nm_per_rad: f64,
    /// About local y (conical, tilting). Unit N·m/rad; typical 100–1e4.
    pub ry_nm_per_rad: f64,
    /// About local z (conical, tilting). Unit N·m/rad; typical 100–1e4.
    pub rz_nm_per_rad: f64,
}

impl From<BushStiffness> for LocalStiffness {
    /// x = axial, y = z = radial, rx = torsional, ry = rz = conical.
    fn from(s: BushStiffness) -> Self {
        LocalStiffness {
            x_n_per_m: s.axial_n_per_m,
            y_n_per_m: s.radial_n_per_m,
            z_n_per_m: s.radial_n_per_m,
            rx_nm_per_rad: s.torsional_nm_per_rad,
            ry_nm_per_rad: s.conical_nm_per_rad,
            rz_nm_per_rad: s.conical_nm_per_rad,
        }
    }
}

impl LocalStiffness {
    /// Field name (as in the vehicle file) of the stiffness in direction `d`.
    #[must_use]
    pub const fn field_name(d: Direction) -> &'static str {
        match d {
            Direction::X => "x_n_per_m",
            Direction::Y => "y_n_per_m",
            Direction::Z => "z_n_per_m",
            Direction::Rx => "rx_nm_per_rad",
            Direction::Ry => "ry_nm_per_rad",
            Direction::Rz => "rz_nm_per_rad",
        }
    }

    /// Stiffness in direction `d` (N/m or N·m/rad).
    #[must_use]
    pub const fn get(&self, d: Direction) -> f64 {
        match d {
            Direction::X => self.x_n_per_m,
            Direction::Y => self.y_n_per_m,
            Direction::Z => self.z_n_per_m,
            Direction::Rx => self.rx_nm_per_rad,
            Direction::Ry => self.ry_nm_per_rad,
            Direction::Rz => self.rz_nm_per_rad,
        }
    }

    /// Sets the stiffness in direction `d` (N/m or N·m/rad).
    pub const fn set(&mut self, d: Direction, v: f64) {
        match d {
            Direction::X => self.x_n_per_m = v,
            Direction::Y => self.y_n_per_m = v,
            Direction::Z => self.z_n_per_m = v,
            Direction::Rx => self.rx_nm_per_rad = v,
            Direction::Ry => self.ry_nm_per_rad = v,
            Direction::Rz => self.rz_nm_per_rad = v,
        }
    }

    /// The six stiffnesses in matrix order (x, y, z, rx, ry, rz).
    #[must_use]
    pub const fn as_array(&self) -> [f64; 6] {
        [
            self.x_n_per_m,
            self.y_n_per_m,
            self.z_n_per_m,
            self.rx_nm_per_rad,
            self.ry_nm_per_rad,
            self.rz_nm_per_rad,
        ]
    }

    /// The stiffnesses from an array in matrix order (x, y, z, rx, ry, rz): the inverse of
    /// [`Self::as_array`].
    #[must_use]
    pub const fn from_array(k: [f64; 6]) -> Self {
        let [x, y, z, rx, ry, rz] = k;
        LocalStiffness {
            x_n_per_m: x,
            y_n_per_m: y,
            z_n_per_m: z,
            rx_nm_per_rad: rx,
            ry_nm_per_rad: ry,
            rz_nm_per_rad: rz,
        }
    }

    /// Every stiffness must be finite and greater than zero (a zero stiffness would leave a
    /// free direction that belongs in a joint, not in a bushing).
    pub fn validate(&self) -> Result<(), Error> {
        for d in Direction::ALL {
            let value = self.get(d);
            if !(value.is_finite() && value > 0.0) {
                return Err(Error::NotPositiveFinite {
                    field: Self::field_name(d),
                    value,
                });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
// Reason: get/set/as_array copy values, so exact equality is the right test.
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;

    #[test]
    fn index_matches_all_order_and_names_are_distinct() {
        for (i, d) in Direction::ALL.iter().enumerate() {
            assert_eq!(d.index(), i);
        }
        let names: Vec<String> = Direction::ALL.iter().map(ToString::to_string).collect();
        assert_eq!(names, ["x", "y", "z", "tx", "ty", "tz"]);
    }

    #[test]
    fn get_set_round_trip_and_array_order() {
        let mut k = LocalStiffness {
            x_n_per_m: 1.0,
            y_n_per_m: 2.0,
            z_n_per_m: 3.0,
            rx_nm_per_rad: 4.0,
            ry_nm_per_rad: 5.0,
            rz_nm_per_rad: 6.0,
        };
        assert_eq!(k.as_array(), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(LocalStiffness::from_array(k.as_array()), k);
        for d in Direction::ALL {
            assert_eq!(k.get(d), k.as_array()[d.index()]);
            k.set(d, 10.0 * (d.index() as f64 + 1.0));
        }
        assert_eq!(k.as_array(), [10.0, 20.0, 30.0, 40.0, 50.0, 60.0]);
        assert!(k.validate().is_ok());
        k.set(Direction::Ry, f64::NAN);
        match k.validate() {
            Err(Error::NotPositiveFinite { field, .. }) => assert_eq!(field, "ry_nm_per_rad"),
            other => panic!("expected NotPositiveFinite, got {other:?}"),
        }
        k.set(Direction::Ry, 1.0);
        k.set(Direction::X, 0.0);
        assert!(matches!(
            k.validate(),
            Err(Error::NotPositiveFinite { field: "x_n_per_m", value }) if value == 0.0
        ));
    }
}
