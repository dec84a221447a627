//! Why a vehicle file was refused.

/// A number as a message shows it: its shortest decimal form between 1e-4 and 1e6 in
/// magnitude (and 0), `{:.6e}` beyond (never 300 digits), and words for what is not finite
/// ("not a number", "infinity", "-infinity"), so that "NaN" never appears as a value. The one
/// number format of every message of the vehicle crate, the study and the command line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        if v.is_nan() {
            f.write_str("not a number")
        } else if v.is_infinite() {
            f.write_str(if v > 0.0 { "infinity" } else { "-infinity" })
        } else if v == 0.0 || (1e-4..1e6).contains(&v.abs()) {
            write!(f, "{}", v + 0.0)
        } else {
            write!(f, "{v:.6e}")
        }
    }
}

/// The three coordinates of a point or direction, each as [`Num`] shows it.
fn triple(v: &[f64; 3]) -> String {
    format!("[{}, {}, {}]", Num(v[0]), Num(v[1]), Num(v[2]))
}

/// Everything that can be wrong with a vehicle file.
///
/// Every variant names the field by its path in the file (`front.bushings[2].rubber.outer_radius_m`),
/// the value found and what is allowed; [`VehicleError::path`] returns the path.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum VehicleError {
    /// The text is not TOML.
    #[error("not a TOML file: {message} (line {line}, column {column})")]
    Syntax {
        /// What the TOML parser found wrong.
        message: String,
        /// 1-based line of the error (0 if unknown).
        line: usize,
        /// 1-based column of the error (0 if unknown).
        column: usize,
    },

    /// A required key is missing.
    #[error("`{path}` is missing: the key is required")]
    MissingField {
        /// Path of the missing key.
        path: String,
    },

    /// A key the schema does not know.
    #[error("`{path}` is not allowed: unknown key ({expected})")]
    UnknownField {
        /// Path of the unknown key.
        path: String,
        /// The keys allowed there, as serde lists them.
        expected: String,
    },

    /// A value that is not one of the allowed names, e.g. an unknown suspension kind.
    #[error("`{path}` = {value:?} is not allowed: {expected}")]
    UnknownVariant {
        /// Path of the key.
        path: String,
        /// The value found.
        value: String,
        /// The values allowed.
        expected: String,
    },

    /// A value of the wrong type or shape (a string for a number, a point of two coordinates).
    #[error("`{path}`: {message}")]
    InvalidValue {
        /// Path of the key.
        path: String,
        /// The deserialiser's message (what was found, what was expected).
        message: String,
    },

    /// A number that is NaN or infinite (TOML allows `nan` and `inf`).
    #[error("`{path}` = {} is not allowed: it must be a finite number", Num(*value))]
    NotFinite {
        /// Path of the number.
        path: String,
        /// The value found.
        value: f64,
    },

    /// A `.tir` file the vehicle names (`tyres.front_tir`, `tyres.rear_tir`) that the caller
    /// could not read.
    #[error("`{path}` = {file:?}: cannot read the .tir file: {message}")]
    TyreFileUnreadable {
        /// Path of the key naming the file.
        path: String,
        /// The file as the vehicle file names it.
        file: String,
        /// Why it could not be read.
        message: String,
    },

    /// A `.tir` file the vehicle names that is not a valid PAC2002 property file (the tyre
    /// crate's error names the line and key).
    #[error("`{path}` = {file:?}: {source}")]
    TyreFile {
        /// Path of the key naming the file.
        path: String,
        /// The file as the vehicle file names it.
        file: String,
        /// The tyre crate's error.
        source: kandc_tyre::Error,
    },

    /// A vehicle that names a `.tir` file whose text was not supplied: parse it with
    /// [`crate::parse_vehicle_with_tyres`].
    #[error(
        "`{path}` = {file:?}: the .tir file was not read (the vehicle must be parsed with its tyre files)"
    )]
    TyreFileNotRead {
        /// Path of the key naming the file.
        path: String,
        /// The file as the vehicle file names it.
        file: String,
    },

    /// A number outside its allowed range (zero or negative lengths, masses, stiffnesses…).
    #[error("`{path}` = {} is not allowed: it must be {allowed}", Num(*value))]
    OutOfRange {
        /// Path of the number.
        path: String,
        /// The value found.
        value: f64,
        /// The allowed range, e.g. `greater than zero`.
        allowed: String,
    },

    /// A number that must exceed another one does not (r2 <= r1, `sweep_max_hz <= sweep_min_hz`).
    #[error(
        "`{path}` = {} is not allowed: it must be greater than `{other_path}` = {}",
        Num(*value),
        Num(*other_value)
    )]
    NotGreater {
        /// Path of the number that must be larger.
        path: String,
        /// Its value.
        value: f64,
        /// Path of the number it must exceed.
        other_path: String,
        /// That number's value.
        other_value: f64,
    },

    /// Two points of one body or joint closer than the allowed minimum.
    #[error(
        "`{path}` = {} is not allowed: it is {distance_m:.3e} m from `{other_path}`, points of one body or joint must be at least {min_distance_m} m apart",
        triple(point)
    )]
    CoincidentPoints {
        /// Path of the second point.
        path: String,
        /// Its coordinates, m.
        point: [f64; 3],
        /// Path of the point it coincides with.
        other_path: String,
        /// Their distance, m.
        distance_m: f64,
        /// The minimum distance allowed, m.
        min_distance_m: f64,
    },

    /// A direction (bush axis, spin axis) that is zero.
    #[error(
        "`{path}` = {} is not allowed: a direction must be non-zero",
        triple(value)
    )]
    ZeroVector {
        /// Path of the direction.
        path: String,
        /// Its components.
        value: [f64; 3],
    },

    /// A name that refers to nothing: a bushing `at` naming no hardpoint, a member that does
    /// not exist.
    #[error("`{path}` = {value:?} is not allowed: it must be one of {}", allowed.join(", "))]
    UnknownReference {
        /// Path of the reference.
        path: String,
        /// The name found.
        value: String,
        /// The names allowed there.
        allowed: Vec<String>,
    },

    /// Two bushings with the same name.
    #[error(
        "`{path}` = {value:?} is not allowed: the name is already used by `{first_path}`, bushing names must be unique across the vehicle"
    )]
    DuplicateName {
        /// Path of the second `name`.
        path: String,
        /// The repeated name.
        value: String,
        /// Path of the first bushing with that name.
        first_path: String,
    },

    /// Two bushings at one point of one axle (`at` repeated): one point takes one bushing.
    #[error(
        "`{path}` = {value:?} is not allowed: `{first_path}` already puts a bushing there; one point takes one bushing (give the two as one bushing with their summed stiffness)"
    )]
    DuplicateLocation {
        /// Path of the second bushing's `at`.
        path: String,
        /// The point named twice.
        value: String,
        /// Path of the first bushing's `at` at that point.
        first_path: String,
    },

    /// A bushing with both or neither of `rubber` and `stiffness`.
    #[error("`{path}` has {found}: a bushing must have exactly one of `rubber` or `stiffness`")]
    BushingStiffnessSource {
        /// Path of the bushing.
        path: String,
        /// What it has (`both` or `neither`).
        found: &'static str,
    },

    /// The wheelbase given differs from a + b.
    #[error(
        "`{path}` = {} is not allowed: it must equal cg_to_front_axle_m + cg_to_rear_axle_m = {} within {tolerance_m} m",
        Num(*value),
        Num(*a_plus_b_m)
    )]
    WheelbaseMismatch {
        /// Path of the wheelbase.
        path: String,
        /// The wheelbase given, m.
        value: f64,
        /// a + b, m.
        a_plus_b_m: f64,
        /// The tolerance, m.
        tolerance_m: f64,
    },

    /// Two values that must agree do not (track vs wheel-centre y, a member's points vs its
    /// kind, a joint given where a bushing already joins).
    #[error("`{path}` = {value} is not allowed: {allowed}")]
    Inconsistent {
        /// Path of the key.
        path: String,
        /// The value found, as written.
        value: String,
        /// What is allowed and why.
        allowed: String,
    },

    /// The bushing crate refused a bush (a derived stiffness that is not finite).
    #[error("`{path}`: {source}")]
    Bushing {
        /// Path of the bushing's `rubber` or `stiffness`.
        path: String,
        /// The bushing crate's error.
        #[source]
        source: kandc_bushing::Error,
    },
}

impl VehicleError {
    /// The path in the file of the field that is wrong (empty for a syntax error).
    #[must_use]
    pub fn path(&self) -> &str {
        match self {
            Self::Syntax { .. } => "",
            Self::MissingField { path }
            | Self::UnknownField { path, .. }
            | Self::UnknownVariant { path, .. }
            | Self::InvalidValue { path, .. }
            | Self::NotFinite { path, .. }
            | Self::OutOfRange { path, .. }
            | Self::TyreFileUnreadable { path, .. }
            | Self::TyreFile { path, .. }
            | Self::TyreFileNotRead { path, .. }
            | Self::NotGreater { path, .. }
            | Self::CoincidentPoints { path, .. }
            | Self::ZeroVector { path, .. }
            | Self::UnknownReference { path, .. }
            | Self::DuplicateName { path, .. }
            | Self::DuplicateLocation { path, .. }
            | Self::BushingStiffnessSource { path, .. }
            | Self::WheelbaseMismatch { path, .. }
            | Self::Inconsistent { path, .. }
            | Self::Bushing { path, .. } => path,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_is_send_sync_static() {
        fn check<T: Send + Sync + 'static + std::error::Error>() {}
        check::<VehicleError>();
    }

    #[test]
    fn numbers_in_messages_are_short_and_never_nan() {
        assert_eq!(Num(1.5).to_string(), "1.5");
        assert_eq!(Num(-0.0).to_string(), "0");
        assert_eq!(Num(1e300).to_string(), "1.000000e300");
        assert_eq!(Num(-2.5e-7).to_string(), "-2.500000e-7");
        assert_eq!(Num(f64::NAN).to_string(), "not a number");
        assert_eq!(Num(f64::NEG_INFINITY).to_string(), "-infinity");
        assert_eq!(Num(1e6).to_string(), "1.000000e6");
        let e = VehicleError::NotFinite {
            path: "body.sprung_mass_kg".into(),
            value: f64::NAN,
        };
        assert_eq!(
            e.to_string(),
            "`body.sprung_mass_kg` = not a number is not allowed: it must be a finite number"
        );
    }

    #[test]
    fn message_names_path_value_and_rule() {
        let e = VehicleError::NotGreater {
            path: "front.bushings[2].rubber.outer_radius_m".into(),
            value: 0.01,
            other_path: "front.bushings[2].rubber.inner_radius_m".into(),
            other_value: 0.012,
        };
        assert_eq!(
            e.to_string(),
            "`front.bushings[2].rubber.outer_radius_m` = 0.01 is not allowed: it must be greater than `front.bushings[2].rubber.inner_radius_m` = 0.012"
        );
        assert_eq!(e.path(), "front.bushings[2].rubber.outer_radius_m");
    }
}
