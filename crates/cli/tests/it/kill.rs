//! Outputs whole under a kill: `kandc optimize` is made to abort (as if killed: no clean-up)
//! right before and right after every rename of its output phase, through the output
//! module's test hooks (`KANDC_TEST_ABORT_BEFORE_RENAME` / `_AFTER_RENAME`), into a new
//! folder and into an existing one holding an old set, a user's file and a user's sub-folder.
//! After each death the folder is the complete old set or the complete new one, the user's
//! entries survive, and a later run removes the killed run's temporary folder.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, Output};

use crate::kandc_ok;

const SET: [&str; 4] = ["pareto.csv", "history.csv", "chosen.json", "table3.csv"];

/// The kandc files of a folder by name.
type Set = BTreeMap<&'static str, Vec<u8>>;

/// `optimize` on a small budget into `out` with `seed`, with optional hook variables.
fn optimize(out: &Path, seed: &str, hook: Option<(&str, usize)>) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kandc"));
    cmd.args([
        "optimize", "--pop", "8", "--gens", "2", "--seed", seed, "--out",
    ])
    .arg(out);
    if let Some((name, n)) = hook {
        cmd.env(name, n.to_string());
    }
    cmd.output().expect("the kandc binary runs")
}

/// The kandc files of `dir` (absent ones left out).
fn kandc_set(dir: &Path) -> Set {
    SET.iter()
        .filter_map(|&n| std::fs::read(dir.join(n)).ok().map(|b| (n, b)))
        .collect()
}

/// The temporary entries beside `dir`.
fn temporaries(parent: &Path) -> Vec<String> {
    std::fs::read_dir(parent)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".kandc-"))
        .collect()
}

/// The complete sets of seeds 1 and 2, from uninterrupted runs.
fn reference_sets(root: &Path) -> (Set, Set) {
    let (a, b) = (root.join("ref1"), root.join("ref2"));
    for (dir, seed) in [(&a, "1"), (&b, "2")] {
        let o = optimize(dir, seed, None);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let (old, new) = (kandc_set(&a), kandc_set(&b));
    assert_eq!((old.len(), new.len()), (4, 4));
    // The two sets differ, so a mix of them would be seen.
    assert!(SET.iter().any(|n| old[n] != new[n]));
    (old, new)
}

#[test]
fn a_killed_output_phase_leaves_a_complete_set() {
    let root = tempfile::tempdir().unwrap();
    let (old, new) = reference_sets(root.path());
    let hooks = [
        "KANDC_TEST_ABORT_BEFORE_RENAME",
        "KANDC_TEST_ABORT_AFTER_RENAME",
    ];

    // A new folder: one rename. Before it, nothing; after it, the complete new set.
    for hook in hooks {
        let parent = root.path().join(format!("new-{hook}"));
        std::fs::create_dir(&parent).unwrap();
        let out = parent.join("opt");
        let o = optimize(&out, "2", Some((hook, 1)));
        assert!(!o.status.success(), "{hook}: the run did not abort");
        let got = kandc_set(&out);
        assert!(got.is_empty() || got == new, "{hook}: {:?}", got.keys());
        assert_eq!(out.exists(), hook.ends_with("AFTER_RENAME"), "{hook}");
        if !out.exists() {
            // The killed run's temporary folder, complete, stays until a later run.
            assert_eq!(temporaries(&parent).len(), 1, "{hook}");
        }
        // A later run finishes the job and removes the stale temporary folder.
        let o = optimize(&out, "2", None);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert_eq!(kandc_set(&out), new);
        assert!(
            temporaries(&parent).is_empty(),
            "{hook}: {:?}",
            temporaries(&parent)
        );
    }

    // An existing folder with the old set, a user's file and a user's sub-folder: the
    // exchange (rename 1), the sub-folder's move (rename 2), then the old set is deleted.
    for hook in hooks {
        for n in 1..=3 {
            let parent = root.path().join(format!("old-{hook}-{n}"));
            std::fs::create_dir(&parent).unwrap();
            let out = parent.join("opt");
            let o = optimize(&out, "1", None);
            assert!(o.status.success());
            std::fs::write(out.join("mine.txt"), "the user's").unwrap();
            std::fs::create_dir(out.join("notes")).unwrap();
            std::fs::write(out.join("notes").join("n.txt"), "also the user's").unwrap();
            let o = optimize(&out, "2", Some((hook, n)));
            let what = format!("{hook}={n}");
            let aborted = !o.status.success();
            let got = kandc_set(&out);
            assert!(
                got == old || got == new,
                "{what}: a mix or a part: {:?}",
                got.keys()
            );
            assert_eq!(
                std::fs::read_to_string(out.join("mine.txt")).unwrap(),
                "the user's",
                "{what}"
            );
            // The sub-folder is in the folder, or (killed between the exchange and its move)
            // in the temporary folder beside it, which no run deletes.
            let in_place = out.join("notes").join("n.txt");
            let in_tmp: Vec<_> = temporaries(&parent)
                .into_iter()
                .map(|t| parent.join(t).join("notes").join("n.txt"))
                .filter(|p| p.exists())
                .collect();
            assert!(in_place.exists() || in_tmp.len() == 1, "{what}");
            let o = optimize(&out, "2", None);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            assert_eq!(kandc_set(&out), new, "{what}");
            let left = temporaries(&parent);
            if in_tmp.is_empty() {
                assert!(left.is_empty(), "{what}: stale {left:?}");
            } else {
                // Kept, and named on standard error.
                assert_eq!(left.len(), 1, "{what}: {left:?}");
                let err = String::from_utf8_lossy(&o.stderr);
                assert!(
                    err.contains(&left[0]) && err.contains("notes"),
                    "{what}: {err}"
                );
            }
            if !aborted {
                // n beyond the renames of this phase: the run completed normally.
                assert_eq!(got, new, "{what}");
            }
        }
    }
}

#[test]
fn a_file_output_is_replaced_whole_and_stale_temporaries_are_removed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("frf.csv");
    std::fs::write(&out, "old").unwrap();
    let path = out.to_str().unwrap();
    for hook in [
        "KANDC_TEST_ABORT_BEFORE_RENAME",
        "KANDC_TEST_ABORT_AFTER_RENAME",
    ] {
        std::fs::write(&out, "old").unwrap();
        let o = Command::new(env!("CARGO_BIN_EXE_kandc"))
            .args(["frf", "--freq", "0:1:0.5", "--out", path])
            .env(hook, "1")
            .output()
            .unwrap();
        assert!(!o.status.success());
        let text = std::fs::read_to_string(&out).unwrap();
        if hook.ends_with("BEFORE_RENAME") {
            assert_eq!(text, "old");
            assert_eq!(temporaries(dir.path()).len(), 1);
        } else {
            assert!(
                text.starts_with("freq_hz,") && text.lines().count() == 4,
                "{text}"
            );
        }
        kandc_ok(&["frf", "--freq", "0:1:0.5", "--out", path]);
        assert!(temporaries(dir.path()).is_empty());
    }
}
