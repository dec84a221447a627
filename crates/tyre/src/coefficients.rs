//! The PAC2002 (MF-Tyre 5.2) coefficients a `.tir` file gives, one field per key, with the
//! default an absent key takes (the crate's missing-coefficient policy: a scaling factor
//! `L…` is 1, every other coefficient 0, as Chrono's PAC2002 reader does).
//!
//! All are dimensionless: slip angle and camber in rad, loads relative to the nominal load.
//! The doc of each field is the key's meaning as TNO property files describe it.

use std::collections::HashMap;
use std::sync::LazyLock;

macro_rules! coefficients {
    ($( $key:literal $field:ident = $default:literal : $doc:literal ),* $(,)?) => {
        /// The PAC2002 Magic Formula coefficients and scaling factors (dimensionless).
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct Coefficients {
            $(
                #[doc = concat!("`", $key, "`: ", $doc, " (default ", stringify!($default), ").")]
                pub $field: f64,
            )*
        }

        /// The index of each field in [`Coefficients::KEYS`].
        #[allow(non_camel_case_types)]
        #[derive(Clone, Copy)]
        enum Slot { $( $field, )* }

        impl Coefficients {
            /// Every key the PAC2002 model reads, in the order of the fields, with its default.
            pub const KEYS: &'static [(&'static str, f64)] = &[ $( ($key, $default), )* ];

            /// The coefficients from values in [`Self::KEYS`] order.
            pub(crate) fn from_values(v: &[f64; Self::KEYS.len()]) -> Self {
                Self { $( $field: v[Slot::$field as usize], )* }
            }
        }

        impl Default for Coefficients {
            /// Every coefficient at its default: the scaling factors 1, the others 0.
            fn default() -> Self {
                Self { $( $field: $default, )* }
            }
        }
    };
}

/// Key → index in [`Coefficients::KEYS`], built once (a string `match` over 150 keys costs a
/// comparison per key for every line of a file).
static INDEX: LazyLock<HashMap<&'static str, usize>> = LazyLock::new(|| {
    Coefficients::KEYS
        .iter()
        .enumerate()
        .map(|(i, (k, _))| (*k, i))
        .collect()
});

/// The index in [`Coefficients::KEYS`] of upper-case `key`, if the model reads it.
pub(crate) fn index_of(key: &str) -> Option<usize> {
    INDEX.get(key).copied()
}

coefficients! {
    // Scaling factors.
    "LFZO" lfzo = 1.0 : "scale factor of the nominal (rated) load",
    "LCX" lcx = 1.0 : "scale factor of the Fx shape factor",
    "LMUX" lmux = 1.0 : "scale factor of the Fx peak friction coefficient",
    "LEX" lex = 1.0 : "scale factor of the Fx curvature factor",
    "LKX" lkx = 1.0 : "scale factor of the Fx slip stiffness",
    "LHX" lhx = 1.0 : "scale factor of the Fx horizontal shift",
    "LVX" lvx = 1.0 : "scale factor of the Fx vertical shift",
    "LGAX" lgax = 1.0 : "scale factor of camber for Fx",
    "LCY" lcy = 1.0 : "scale factor of the Fy shape factor",
    "LMUY" lmuy = 1.0 : "scale factor of the Fy peak friction coefficient",
    "LEY" ley = 1.0 : "scale factor of the Fy curvature factor",
    "LKY" lky = 1.0 : "scale factor of the Fy cornering stiffness",
    "LHY" lhy = 1.0 : "scale factor of the Fy horizontal shift",
    "LVY" lvy = 1.0 : "scale factor of the Fy vertical shift",
    "LGAY" lgay = 1.0 : "scale factor of camber for Fy",
    "LTR" ltr = 1.0 : "scale factor of the peak of the pneumatic trail",
    "LRES" lres = 1.0 : "scale factor of the offset of the residual torque",
    "LGAZ" lgaz = 1.0 : "scale factor of camber for Mz",
    "LXAL" lxal = 1.0 : "scale factor of the slip-angle influence on Fx",
    "LYKA" lyka = 1.0 : "scale factor of the slip-ratio influence on Fy",
    "LVYKA" lvyka = 1.0 : "scale factor of the slip-ratio-induced Fy",
    "LS" ls = 1.0 : "scale factor of the moment arm of Fx",
    "LSGKP" lsgkp = 1.0 : "scale factor of the relaxation length of Fx",
    "LSGAL" lsgal = 1.0 : "scale factor of the relaxation length of Fy",
    "LMX" lmx = 1.0 : "scale factor of the overturning couple",
    "LVMX" lvmx = 1.0 : "scale factor of the Mx vertical shift",
    "LMY" lmy = 1.0 : "scale factor of the rolling resistance torque",
    // Longitudinal force.
    "PCX1" pcx1 = 0.0 : "shape factor Cfx for the longitudinal force",
    "PDX1" pdx1 = 0.0 : "longitudinal friction Mux at Fznom",
    "PDX2" pdx2 = 0.0 : "variation of friction Mux with load",
    "PDX3" pdx3 = 0.0 : "variation of friction Mux with camber squared",
    "PEX1" pex1 = 0.0 : "longitudinal curvature Efx at Fznom",
    "PEX2" pex2 = 0.0 : "variation of curvature Efx with load",
    "PEX3" pex3 = 0.0 : "variation of curvature Efx with load squared",
    "PEX4" pex4 = 0.0 : "factor in curvature Efx while driving",
    "PKX1" pkx1 = 0.0 : "longitudinal slip stiffness Kfx/Fz at Fznom",
    "PKX2" pkx2 = 0.0 : "variation of slip stiffness Kfx/Fz with load",
    "PKX3" pkx3 = 0.0 : "exponent in slip stiffness Kfx/Fz with load",
    "PHX1" phx1 = 0.0 : "horizontal shift Shx at Fznom",
    "PHX2" phx2 = 0.0 : "variation of shift Shx with load",
    "PVX1" pvx1 = 0.0 : "vertical shift Svx/Fz at Fznom",
    "PVX2" pvx2 = 0.0 : "variation of shift Svx/Fz with load",
    "RBX1" rbx1 = 0.0 : "slope factor of the combined-slip Fx reduction",
    "RBX2" rbx2 = 0.0 : "variation of the slope of the Fx reduction with slip ratio",
    "RCX1" rcx1 = 0.0 : "shape factor of the combined-slip Fx reduction",
    "REX1" rex1 = 0.0 : "curvature factor of the combined Fx",
    "REX2" rex2 = 0.0 : "curvature factor of the combined Fx with load",
    "RHX1" rhx1 = 0.0 : "shift factor of the combined-slip Fx reduction",
    "PTX1" ptx1 = 0.0 : "relaxation length SigKap0/Fz at Fznom",
    "PTX2" ptx2 = 0.0 : "variation of SigKap0/Fz with load",
    "PTX3" ptx3 = 0.0 : "variation of SigKap0/Fz with the exponent of load",
    // Overturning couple.
    "QSX1" qsx1 = 0.0 : "lateral-force-induced overturning couple",
    "QSX2" qsx2 = 0.0 : "camber-induced overturning couple",
    "QSX3" qsx3 = 0.0 : "Fy-induced overturning couple",
    "QSX4" qsx4 = 0.0 : "Fz-induced overturning couple due to lateral tyre deflection",
    "QSX5" qsx5 = 0.0 : "Fz-induced overturning couple due to lateral tyre deflection",
    "QSX6" qsx6 = 0.0 : "Fz-induced overturning couple due to lateral tyre deflection",
    "QSX7" qsx7 = 0.0 : "Fz-induced overturning couple due to lateral tyre deflection by camber",
    "QSX8" qsx8 = 0.0 : "Fz-induced overturning couple due to lateral tyre deflection by Fy",
    "QSX9" qsx9 = 0.0 : "Fz-induced overturning couple due to lateral tyre deflection by Fy",
    "QSX10" qsx10 = 0.0 : "load dependency of the camber-induced overturning couple",
    "QSX11" qsx11 = 0.0 : "load dependency of the camber-induced overturning couple",
    // Lateral force.
    "PCY1" pcy1 = 0.0 : "shape factor Cfy for the lateral force",
    "PDY1" pdy1 = 0.0 : "lateral friction Muy",
    "PDY2" pdy2 = 0.0 : "variation of friction Muy with load",
    "PDY3" pdy3 = 0.0 : "variation of friction Muy with camber squared",
    "PEY1" pey1 = 0.0 : "lateral curvature Efy at Fznom",
    "PEY2" pey2 = 0.0 : "variation of curvature Efy with load",
    "PEY3" pey3 = 0.0 : "zero-order camber dependency of curvature Efy",
    "PEY4" pey4 = 0.0 : "variation of curvature Efy with camber",
    "PKY1" pky1 = 0.0 : "maximum value of stiffness Kfy/Fznom",
    "PKY2" pky2 = 0.0 : "load at which Kfy reaches its maximum value, over Fznom",
    "PKY3" pky3 = 0.0 : "variation of Kfy/Fznom with camber",
    "PHY1" phy1 = 0.0 : "horizontal shift Shy at Fznom",
    "PHY2" phy2 = 0.0 : "variation of shift Shy with load",
    "PHY3" phy3 = 0.0 : "variation of shift Shy with camber",
    "PVY1" pvy1 = 0.0 : "vertical shift Svy/Fz at Fznom",
    "PVY2" pvy2 = 0.0 : "variation of shift Svy/Fz with load",
    "PVY3" pvy3 = 0.0 : "variation of shift Svy/Fz with camber",
    "PVY4" pvy4 = 0.0 : "variation of shift Svy/Fz with camber and load",
    "RBY1" rby1 = 0.0 : "slope factor of the combined-slip Fy reduction",
    "RBY2" rby2 = 0.0 : "variation of the slope of the Fy reduction with slip angle",
    "RBY3" rby3 = 0.0 : "shift term for slip angle in the slope of the Fy reduction",
    "RCY1" rcy1 = 0.0 : "shape factor of the combined-slip Fy reduction",
    "REY1" rey1 = 0.0 : "curvature factor of the combined Fy",
    "REY2" rey2 = 0.0 : "curvature factor of the combined Fy with load",
    "RHY1" rhy1 = 0.0 : "shift factor of the combined-slip Fy reduction",
    "RHY2" rhy2 = 0.0 : "shift factor of the combined-slip Fy reduction with load",
    "RVY1" rvy1 = 0.0 : "slip-ratio-induced side force Svyk/(Muy Fz) at Fznom",
    "RVY2" rvy2 = 0.0 : "variation of Svyk/(Muy Fz) with load",
    "RVY3" rvy3 = 0.0 : "variation of Svyk/(Muy Fz) with camber",
    "RVY4" rvy4 = 0.0 : "variation of Svyk/(Muy Fz) with slip angle",
    "RVY5" rvy5 = 0.0 : "variation of Svyk/(Muy Fz) with slip ratio",
    "RVY6" rvy6 = 0.0 : "variation of Svyk/(Muy Fz) with atan(slip ratio)",
    "PTY1" pty1 = 0.0 : "peak value of the relaxation length SigAlp0/R0",
    "PTY2" pty2 = 0.0 : "value of Fz/Fznom where SigAlp0 is extreme",
    // Rolling resistance moment.
    "QSY1" qsy1 = 0.0 : "rolling resistance torque coefficient",
    "QSY2" qsy2 = 0.0 : "rolling resistance torque depending on Fx",
    "QSY3" qsy3 = 0.0 : "rolling resistance torque depending on speed",
    "QSY4" qsy4 = 0.0 : "rolling resistance torque depending on speed to the fourth",
    "QSY5" qsy5 = 0.0 : "rolling resistance torque depending on camber squared",
    "QSY6" qsy6 = 0.0 : "rolling resistance torque depending on camber squared and load",
    "QSY7" qsy7 = 0.0 : "exponent of the load in the rolling resistance torque",
    // Aligning torque.
    "QBZ1" qbz1 = 0.0 : "trail slope factor Bpt at Fznom",
    "QBZ2" qbz2 = 0.0 : "variation of slope Bpt with load",
    "QBZ3" qbz3 = 0.0 : "variation of slope Bpt with load squared",
    "QBZ4" qbz4 = 0.0 : "variation of slope Bpt with camber",
    "QBZ5" qbz5 = 0.0 : "variation of slope Bpt with absolute camber",
    "QBZ9" qbz9 = 0.0 : "slope factor Br of the residual torque Mzr",
    "QBZ10" qbz10 = 0.0 : "slope factor Br of the residual torque Mzr, times By Cy",
    "QCZ1" qcz1 = 0.0 : "shape factor Cpt of the pneumatic trail",
    "QDZ1" qdz1 = 0.0 : "peak trail Dpt'' = Dpt Fznom/(Fz R0)",
    "QDZ2" qdz2 = 0.0 : "variation of peak Dpt'' with load",
    "QDZ3" qdz3 = 0.0 : "variation of peak Dpt'' with camber",
    "QDZ4" qdz4 = 0.0 : "variation of peak Dpt'' with camber squared",
    "QDZ6" qdz6 = 0.0 : "peak residual torque Dmr'' = Dmr/(Fz R0)",
    "QDZ7" qdz7 = 0.0 : "variation of peak factor Dmr'' with load",
    "QDZ8" qdz8 = 0.0 : "variation of peak factor Dmr'' with camber",
    "QDZ9" qdz9 = 0.0 : "variation of peak factor Dmr'' with camber and load",
    "QEZ1" qez1 = 0.0 : "trail curvature Ept at Fznom",
    "QEZ2" qez2 = 0.0 : "variation of curvature Ept with load",
    "QEZ3" qez3 = 0.0 : "variation of curvature Ept with load squared",
    "QEZ4" qez4 = 0.0 : "variation of curvature Ept with the sign of the trail slip angle",
    "QEZ5" qez5 = 0.0 : "variation of Ept with camber and the sign of the trail slip angle",
    "QHZ1" qhz1 = 0.0 : "trail horizontal shift Sht at Fznom",
    "QHZ2" qhz2 = 0.0 : "variation of shift Sht with load",
    "QHZ3" qhz3 = 0.0 : "variation of shift Sht with camber",
    "QHZ4" qhz4 = 0.0 : "variation of shift Sht with camber and load",
    "SSZ1" ssz1 = 0.0 : "nominal value of s/R0, the effect of Fx on Mz",
    "SSZ2" ssz2 = 0.0 : "variation of the distance s/R0 with Fy/Fznom",
    "SSZ3" ssz3 = 0.0 : "variation of the distance s/R0 with camber",
    "SSZ4" ssz4 = 0.0 : "variation of the distance s/R0 with load and camber",
}

#[cfg(test)]
// Reason: the values compared are exact (defaults, conversion factors as written).
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;

    #[test]
    fn indices_are_the_positions_in_keys_and_fields_follow_them() {
        let mut values = [0.0; Coefficients::KEYS.len()];
        for (i, &(key, _)) in Coefficients::KEYS.iter().enumerate() {
            assert_eq!(index_of(key), Some(i), "{key}");
            values[i] = i as f64;
        }
        assert!(index_of("VERTICAL_STIFFNESS").is_none());
        let c = Coefficients::from_values(&values);
        assert_eq!(
            (c.lfzo, c.pcx1, c.ssz4),
            (0.0, 27.0, (Coefficients::KEYS.len() - 1) as f64)
        );
        let d = Coefficients::default();
        assert_eq!((d.lfzo, d.lmuy, d.pcx1), (1.0, 1.0, 0.0));
    }
}
