//! The report's account of the chosen design as an HTML fragment: the warnings, every
//! engineering constraint of the original and the chosen design (value, limit, margin), the
//! variables beside their bounds, the K&C of both cars side by side, and the study file that
//! reruns the study.

use std::fmt::Write as _;

use crate::config::StudyConfig;
use crate::constraints::ConstraintValue;
use crate::figures::format_number;
use crate::report::escape;
use crate::study::StudyResult;

/// A number for a table cell (`–` for a value that could not be computed).
fn cell(v: Option<f64>) -> String {
    v.map_or_else(|| "–".to_owned(), format_number)
}

/// The paragraph on the full-vehicle check: its limits, where it ran, how many designs it
/// went through and whether the chosen one passes.
fn full_vehicle_paragraph(fv: &crate::constraints::full_vehicle::FullVehicleOutcome) -> String {
    format!(
        "<p>Full-vehicle check (ISO 4138 constant radius: maximum lateral acceleration at \
         least {} of the original's{}; ISO 3888-2 lane change: no more cones struck than \
         the original{}, passed if it passed), {}: {} of the {} designs passing every other \
         constraint checked in the choice order; the chosen design {}.</p>",
        format_number(1.0 - fv.checks.lat_acc_tolerance),
        if fv.checks.min_lat_acc_g > 0.0 {
            format!(" and {} g", format_number(fv.checks.min_lat_acc_g))
        } else {
            String::new()
        },
        if fv.checks.extra_cone_strikes > 0 {
            format!(" plus {}", fv.checks.extra_cone_strikes)
        } else {
            String::new()
        },
        match fv.checks.mode {
            crate::constraints::full_vehicle::FullVehicleMode::Loop => {
                "inside the optimisation and on the final front"
            }
            _ => "on the final front",
        },
        fv.checked,
        fv.candidates,
        if fv.passed {
            "passes it"
        } else {
            "<strong>FAILS the full-vehicle check</strong>"
        }
    )
}

/// The fragment (module doc), to be placed in the report's body.
#[must_use]
pub fn constraints_html(r: &StudyResult) -> String {
    let c = &r.optimisation.constraints;
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<p>{} of {} points of the final front pass every constraint (checked {}). The chosen \
         design {}.</p>",
        c.feasible_points,
        r.optimisation.front.len(),
        match c.settings.in_loop {
            crate::constraints::InLoopChecks::None => "on the final front",
            crate::constraints::InLoopChecks::Kc => {
                "on the final front; the K&amp;C windows also inside the optimisation"
            }
            crate::constraints::InLoopChecks::All =>
                "inside the optimisation and on the final front",
        },
        if c.chosen_feasible {
            "passes every constraint"
        } else {
            "<strong>does not pass every constraint</strong>"
        }
    );
    if let Some(fv) = &c.full_vehicle {
        h.push_str(&full_vehicle_paragraph(fv));
    }
    if c.warnings.is_empty() {
        h.push_str(
            "<p>No warnings: no variable on a bound, no constraint within 5 % of its limit.</p>\n",
        );
    } else {
        h.push_str("<p><strong>Warnings</strong></p>\n<ul>\n");
        for w in &c.warnings {
            let _ = writeln!(h, "<li>{}</li>", escape(w));
        }
        h.push_str("</ul>\n");
    }
    h.push_str(
        "<div class=tw><table><tr><th class=l>constraint</th><th class=l>unit</th><th>limit</th>\
         <th>original</th><th>original margin</th><th>chosen</th><th>chosen margin</th>\
         <th class=l>holds</th><th class=l>note</th></tr>\n",
    );
    for (i, ch) in c.chosen.values.iter().enumerate() {
        let orig: Option<&ConstraintValue> = c.original.values.get(i).filter(|o| o.name == ch.name);
        let bound = if ch.upper { "≤ " } else { "≥ " };
        let _ = writeln!(
            h,
            "<tr><td class=l>{}</td><td class=l>{}</td><td>{bound}{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td class=l>{}</td><td class=l>{}</td></tr>",
            escape(&ch.name),
            escape(ch.unit),
            format_number(ch.limit),
            cell(orig.and_then(|o| o.value)),
            cell(orig.and_then(|o| o.margin)),
            cell(ch.value),
            cell(ch.margin),
            if ch.satisfied {
                "yes"
            } else {
                "<strong>no</strong>"
            },
            escape(ch.note.as_deref().unwrap_or(""))
        );
    }
    h.push_str("</table></div>\n");
    h.push_str("<h3>Variables of the chosen design</h3>\n<div class=tw><table><tr><th class=l>variable</th><th>lower</th><th>upper</th><th>original</th><th>chosen</th><th class=l>on a bound</th></tr>\n");
    for v in &c.variables {
        let _ = writeln!(
            h,
            "<tr><td class=l>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=l>{}</td></tr>",
            escape(&v.name),
            format_number(v.lower),
            format_number(v.upper),
            format_number(v.original),
            format_number(v.chosen),
            v.at_bound().unwrap_or("")
        );
    }
    h.push_str("</table></div>\n");
    h.push_str("<h3>Study file (study.toml)</h3>\n");
    match StudyConfig::from_settings(&r.settings).to_toml() {
        Ok(t) => {
            let _ = writeln!(h, "<pre>{}</pre>", escape(&t));
        }
        Err(e) => {
            let _ = writeln!(h, "<p>{}</p>", escape(&e.to_string()));
        }
    }
    h
}
