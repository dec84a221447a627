//! Where the vehicle comes from: `--vehicle FILE` or the embedded reference vehicle.

use std::path::Path;

/// The reference vehicle file, embedded in the binary (`kandc vehicle default` prints it).
pub(crate) const DEFAULT_VEHICLE_TOML: &str = include_str!("../../../fixtures/vehicles/sedan.toml");

/// Read the vehicle file's text: the named file, or the embedded default.
pub(crate) fn vehicle_text(path: Option<&Path>) -> anyhow::Result<String> {
    match path {
        Some(p) => std::fs::read_to_string(p)
            .map_err(|e| anyhow::anyhow!("cannot read vehicle file {}: {e}", p.display())),
        None => Ok(DEFAULT_VEHICLE_TOML.to_owned()),
    }
}

/// Read and parse the vehicle (`--vehicle FILE` or the embedded default) with the `.tir` files
/// it names (`tyres.front_tir`, `tyres.rear_tir`), read relative to the vehicle file's folder
/// (the working directory for the embedded default, which names none). The keys a `.tir`
/// lacks (the tyre crate's absent-coefficient policy) are listed once per file on standard
/// error. Every failure is bad input (exit 2) and names the vehicle key and, for a malformed
/// `.tir`, its line and key.
pub(crate) fn load_vehicle(path: Option<&Path>) -> anyhow::Result<kandc_vehicle::Vehicle> {
    let text = vehicle_text(path)?;
    let folder = path
        .and_then(Path::parent)
        .map_or_else(|| Path::new(".").to_owned(), Path::to_owned);
    let vehicle = kandc_vehicle::parse_vehicle_with_tyres(&text, |file| {
        let full = folder.join(file);
        std::fs::read_to_string(&full).map_err(|e| format!("{}: {e}", full.display()))
    })
    .map_err(kandc_vehicle::Error::from)?;
    let t = &vehicle.tyres;
    let mut reported: Vec<&str> = Vec::new();
    for (key, file, tir) in [
        ("tyres.front_tir", &t.front_tir, &t.tir_files.front),
        ("tyres.rear_tir", &t.rear_tir, &t.tir_files.rear),
    ] {
        if let (Some(file), Some(tir)) = (file, tir)
            && !reported.contains(&file.as_str())
            && !tir.absent.is_empty()
        {
            eprintln!(
                "note: {key} = {file:?} lacks {} key(s), taken as 0 (scaling factors 1): {}",
                tir.absent.len(),
                tir.absent.join(", ")
            );
            reported.push(file);
        }
    }
    Ok(vehicle)
}
