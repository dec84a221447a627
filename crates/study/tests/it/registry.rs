//! Every registered figure builds on the reference vehicle, renders byte-stably and has a
//! snapshot test (a `snapshots/it__<module>__<id>.snap` file).

use kandc_study::figures::{all_figures, figure_ids};
use kandc_study::render::{figure_files, render_svg};

#[test]
fn every_figure_renders_byte_stably_and_has_a_snapshot() {
    let ctx = crate::reference_ctx();
    let figures = all_figures(ctx).unwrap();
    assert_eq!(
        figures.iter().map(|f| f.id.as_str()).collect::<Vec<_>>(),
        figure_ids()
    );
    let snapshots = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/it/snapshots");
    let names: Vec<String> = std::fs::read_dir(snapshots)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    for fig in &figures {
        let a = render_svg(fig).unwrap();
        let b = render_svg(&fig.clone()).unwrap();
        assert!(a == b, "{}: two renders differ", fig.id);
        let suffix = format!("__{}.snap", fig.id);
        assert!(
            names.iter().any(|n| n.ends_with(&suffix)),
            "{} has no snapshot test (no *{suffix} in {snapshots})",
            fig.id
        );
    }
    let files = figure_files(&figures).unwrap();
    assert_eq!(files.len(), 2 * figures.len());
    assert_eq!(files[0].name, format!("{}.svg", figures[0].id));
    assert_eq!(files[1].name, format!("{}.csv", figures[0].id));
}

#[test]
fn a_bad_vehicle_is_a_vehicle_error() {
    let err = kandc_study::figures::FigureContext::new("this is not toml = = =").unwrap_err();
    assert!(
        matches!(err, kandc_study::figures::FigureError::Vehicle { .. }),
        "{err:?}"
    );
}
