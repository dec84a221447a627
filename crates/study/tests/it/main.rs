//! Integration tests of kandc-study: one snapshot test per registered figure (checked against
//! hand calculations), and the study chain.

mod compliance_range;
mod constraints;
mod fig04;
mod fig08_09;
mod fig11_19;
mod fig20_21;
mod fig_full_vehicle;
mod fig_tyre;
mod full_vehicle_set;
mod fv_constraints;
mod reference_vehicles;
mod registry;
mod study_chain;
mod study_config;
mod study_figures;
mod study_real;
mod study_support;
mod tyre_agreement;

/// The reference vehicle's figure context, made once for the whole test binary, so that the
/// study run behind Figs 22-41 is computed once and every test reads the same one.
pub(crate) fn reference_ctx() -> &'static kandc_study::figures::FigureContext {
    static CTX: std::sync::LazyLock<kandc_study::figures::FigureContext> =
        std::sync::LazyLock::new(|| {
            kandc_study::figures::FigureContext::reference()
                .expect("the reference vehicle is valid")
        });
    &CTX
}
