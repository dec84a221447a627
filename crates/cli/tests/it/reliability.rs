//! Bad command lines, one table: each must exit with its documented code (2 bad input, 1 a
//! failed computation), name the option (or the output column/field) in its message, show
//! no number as "NaN" or as a run of hundreds of digits, and write nothing.

use crate::kandc;

/// One bad command line: its arguments (`{out}` is replaced by a path in a fresh folder), the
/// exit code and words the message must hold.
struct Case {
    args: &'static [&'static str],
    code: i32,
    words: &'static [&'static str],
}

const CASES: &[Case] = &[
    // Negative numbers reach the range check (not clap's "unexpected argument '-1'"), and the
    // message speaks the option's unit.
    Case {
        args: &["frf", "--freq", "-1:2:0.1"],
        code: 2,
        words: &["--freq", "MIN -1 Hz is below the lowest allowed, 0 Hz"],
    },
    Case {
        args: &["frf", "--freq", "0:2000:1"],
        code: 2,
        words: &[
            "--freq",
            "MAX 2000 Hz is above the highest allowed, 1000 Hz",
        ],
    },
    Case {
        args: &["frf", "--freq", "0:1e300:1e290"],
        code: 2,
        words: &["--freq", "1.000000e300 Hz"],
    },
    Case {
        args: &["frf", "--freq", "0:3:0"],
        code: 2,
        words: &["--freq", "STEP 0 Hz must be greater than 0 Hz"],
    },
    Case {
        args: &["frf", "--freq", "0:NaN:0.1"],
        code: 2,
        words: &["--freq", "MAX is not finite"],
    },
    Case {
        args: &["frf", "--freq", "0:1000:0.0001"],
        code: 2,
        words: &["--freq", "at most 100000"],
    },
    Case {
        args: &["steady", "--lat-acc", "-1.2:1:0.1"],
        code: 2,
        words: &["--lat-acc", "MIN -1.2 g"],
    },
    Case {
        args: &["kinematics", "--axle", "front", "--travel", "-800:80:5"],
        code: 2,
        words: &[
            "--travel",
            "MIN -800 mm is below the lowest allowed, -500 mm",
        ],
    },
    Case {
        args: &["kinematics", "--axle", "rear", "--travel", "80:-80:5"],
        code: 2,
        words: &["--travel", "MAX -80 mm is below MIN 80 mm"],
    },
    Case {
        args: &["kinematics", "--axle", "front", "--travel", "-400:400:5"],
        code: 2,
        words: &["--travel", "wheel travel of -400 mm"],
    },
    Case {
        args: &["compliance", "--axle", "front", "--range", "-1e6:0:1000"],
        code: 2,
        words: &["--range", "N is below the lowest allowed, -50000 N"],
    },
    Case {
        args: &[
            "compliance",
            "--axle",
            "front",
            "--load",
            "aligning",
            "--range",
            "-6000:0:100",
        ],
        code: 2,
        words: &["--range", "MIN -6000 N m"],
    },
    Case {
        args: &["optimize", "--bounds", "-1:1", "--out", "{out}"],
        code: 2,
        words: &["--bounds", "lower_bound"],
    },
    Case {
        args: &["study", "--bounds", "0.2:-1e300", "--out", "{out}"],
        code: 2,
        words: &["--bounds", "upper_bound", "-1.000000e300"],
    },
    // Counts: refused above their documented limits, the same in every command.
    Case {
        args: &["optimize", "--pop", "10000000", "--out", "{out}"],
        code: 2,
        words: &["--pop", "largest allowed, 10000"],
    },
    Case {
        args: &["study", "--pop", "10000000", "--out", "{out}"],
        code: 2,
        words: &["--pop", "largest allowed, 10000"],
    },
    Case {
        args: &["moea", "--problem", "zdt1", "--pop", "10000000"],
        code: 2,
        words: &["--pop", "largest allowed, 10000"],
    },
    Case {
        args: &["moea", "--problem", "zdt1", "--gens", "100000000"],
        code: 2,
        words: &["--gens", "largest allowed, 100000"],
    },
    Case {
        args: &["optimize", "--gens", "100000000", "--out", "{out}"],
        code: 2,
        words: &["--gens", "largest allowed, 100000"],
    },
    Case {
        args: &[
            "moea",
            "--problem",
            "zdt1",
            "--pop",
            "10000",
            "--gens",
            "5000",
        ],
        code: 2,
        words: &["--pop", "--gens", "at most 10000000"],
    },
    Case {
        args: &[
            "optimize", "--pop", "10000", "--gens", "2000", "--out", "{out}",
        ],
        code: 2,
        words: &["--pop", "--gens", "at most 10000000"],
    },
    Case {
        args: &["moea", "--problem", "zdt1", "--evals", "100000000"],
        code: 2,
        words: &["--evals", "largest allowed, 10000000"],
    },
    Case {
        args: &["moea", "--problem", "dtlz2", "--objectives", "50"],
        code: 2,
        words: &["--objectives", "largest allowed, 10"],
    },
    Case {
        args: &["moea", "--problem", "zdt1", "--vars", "100000"],
        code: 2,
        words: &["--vars", "largest allowed, 1000"],
    },
    Case {
        args: &[
            "moea",
            "--problem",
            "zdt1",
            "--vars",
            "1000",
            "--pop",
            "1000",
            "--gens",
            "1000",
            "--out",
            "{out}",
        ],
        code: 2,
        words: &["--out", "history", "100000000"],
    },
    Case {
        args: &["sensitivity", "--select", "0"],
        code: 2,
        words: &["--select", "smallest allowed, 1"],
    },
    Case {
        args: &["optimize", "--select", "0", "--out", "{out}"],
        code: 2,
        words: &["--select", "smallest allowed, 1"],
    },
    Case {
        args: &["sensitivity", "--select", "101"],
        code: 2,
        words: &["--select", "largest allowed, 100"],
    },
    // --out at something that is not what the command writes.
    Case {
        args: &["optimize", "--pop", "8", "--gens", "2", "--out", "{file}"],
        code: 2,
        words: &["--out", "is not a folder"],
    },
    Case {
        args: &["study", "--out", "{file}"],
        code: 2,
        words: &["--out", "is not a folder"],
    },
    Case {
        args: &["moea", "--problem", "zdt1", "--out", "{file}"],
        code: 2,
        words: &["--out", "is not a folder"],
    },
    Case {
        args: &["sweep", "--out", "{file}"],
        code: 2,
        words: &["--out", "is not a folder"],
    },
    Case {
        args: &["step", "--out", "{file}"],
        code: 2,
        words: &["--out", "is not a folder"],
    },
    Case {
        args: &["frf", "--out", "{dir}"],
        code: 2,
        words: &["--out", "is a folder"],
    },
    // Non-finite or absurd numbers: named, never shown as NaN or 300 digits.
    Case {
        args: &["frf", "--speed", "NaN"],
        code: 2,
        words: &["--speed not a number is not allowed"],
    },
    Case {
        args: &["step", "--amplitude-deg", "1e300"],
        code: 2,
        words: &["--amplitude-deg 1.000000e300 is not allowed"],
    },
    Case {
        args: &["steady", "--radius", "-inf"],
        code: 2,
        words: &["--radius -infinity is not allowed"],
    },
    Case {
        args: &["sweep", "--sweep-time", "-5"],
        code: 2,
        words: &["--sweep-time -5 is not allowed"],
    },
    Case {
        args: &["step", "--ramp-time", "-0.1"],
        code: 2,
        words: &["--ramp-time -0.1 is not allowed"],
    },
    Case {
        args: &[
            "bushing",
            "--inner-radius",
            "1e-300",
            "--outer-radius",
            "0.03",
            "--length",
            "0.05",
            "--shear-modulus",
            "1e6",
        ],
        code: 1,
        words: &["radial_n_per_m", "is not finite"],
    },
    Case {
        args: &[
            "optimize",
            "--max-compliance-factor",
            "NaN",
            "--out",
            "{out}",
        ],
        code: 2,
        words: &["max_compliance_factor", "not a number"],
    },
];

/// Whether `text` holds a run of more than 20 digits (a number printed in full).
fn has_long_number(text: &str) -> bool {
    let mut run = 0;
    for c in text.chars() {
        run = if c.is_ascii_digit() { run + 1 } else { 0 };
        if run > 20 {
            return true;
        }
    }
    false
}

#[test]
fn bad_command_lines_are_named_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a_file.txt");
    std::fs::write(&file, "the user's").unwrap();
    let folder = dir.path().join("a_folder");
    std::fs::create_dir(&folder).unwrap();
    let out = dir.path().join("results");
    for case in CASES {
        let args: Vec<String> = case
            .args
            .iter()
            .map(|a| match *a {
                "{out}" => out.to_string_lossy().into_owned(),
                "{file}" => file.to_string_lossy().into_owned(),
                "{dir}" => folder.to_string_lossy().into_owned(),
                other => other.to_owned(),
            })
            .collect();
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = kandc(&refs);
        let err = String::from_utf8_lossy(&o.stderr);
        let what = format!("kandc {}", case.args.join(" "));
        assert_eq!(o.status.code(), Some(case.code), "{what}: {err}");
        for w in case.words {
            assert!(err.contains(w), "{what}: no {w:?} in {err}");
        }
        // No number shown as "NaN" or in full (the user's own text, which clap repeats, aside).
        let shown = args
            .iter()
            .fold(err.to_string(), |e, a| e.replace(a.as_str(), ""));
        assert!(
            !shown.contains("NaN") && !has_long_number(&shown),
            "{what}: {err}"
        );
        assert!(
            !err.contains("unexpected argument"),
            "{what}: a negative number read as a flag: {err}"
        );
        assert!(o.stdout.is_empty(), "{what} printed output");
        // Nothing written: the folder holds the two entries made above, the file is intact.
        let names: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 2, "{what} wrote {names:?}");
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "the user's");
        assert_eq!(std::fs::read_dir(&folder).unwrap().count(), 0, "{what}");
    }
}

#[test]
fn every_help_states_ranges_and_ends_with_examples() {
    for cmd in [
        "bushing",
        "kinematics",
        "compliance",
        "coefficients",
        "frf",
        "objectives",
        "steady",
        "sweep",
        "step",
        "sensitivity",
        "optimize",
        "moea",
        "study",
    ] {
        let o = kandc(&[cmd, "--help"]);
        let help = String::from_utf8(o.stdout).unwrap();
        let examples = help
            .rfind("Examples:")
            .unwrap_or_else(|| panic!("{cmd}: no examples in {help}"));
        let lines: Vec<&str> = help[examples..].lines().skip(1).collect();
        assert!(
            !lines.is_empty() && lines.iter().all(|l| l.trim().starts_with("kandc ")),
            "{cmd}: {help}"
        );
    }
    // The limits are in the help, as the option's own unit and range.
    for (cmd, words) in [
        (
            "frf",
            &["0 <= MIN <= MAX <= 1000 Hz", "at most 100000 values"][..],
        ),
        ("kinematics", &["-500 <= MIN <= MAX <= 500 mm"]),
        ("optimize", &["4 to 10000", "1 to 100000", "1 to 100"]),
        (
            "moea",
            &["2 to 10000", "1 to 100000", "2 to 10 ", "[default: 1]"],
        ),
        ("study", &["4 to 10000", "[default: 1]"]),
    ] {
        let help = String::from_utf8(kandc(&[cmd, "--help"]).stdout).unwrap();
        let flat = help.split_whitespace().collect::<Vec<_>>().join(" ");
        for w in words {
            let w = w.split_whitespace().collect::<Vec<_>>().join(" ");
            assert!(flat.contains(&w), "{cmd}: no {w:?} in {help}");
        }
    }
}

/// Ctrl-C in an optimising command (simulated at a chosen generation by the interrupt
/// module's test hook): what is finished is written, marked incomplete, and the exit code is
/// 130.
#[test]
fn an_interrupted_optimisation_writes_what_is_finished_and_exits_130() {
    let dir = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_kandc"))
            .args(args)
            .env("KANDC_TEST_INTERRUPT_AT_GENERATION", "2")
            .output()
            .unwrap()
    };
    let json = |p: std::path::PathBuf| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
    };
    // optimize: generations 0, 1 and 2 of 10 finished.
    let opt = dir.path().join("opt");
    let o = run(&[
        "optimize",
        "--pop",
        "8",
        "--gens",
        "10",
        "--out",
        opt.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(
        err.contains("interrupted: stopped after 3 of 10 generations"),
        "{err}"
    );
    let chosen = json(opt.join("chosen.json"));
    assert_eq!(chosen["complete"], false);
    assert_eq!(chosen["generations_run"], 3);
    assert!(chosen["stop_reason"].as_str().unwrap().contains("Ctrl-C"));
    let history = std::fs::read_to_string(opt.join("history.csv")).unwrap();
    assert_eq!(history.lines().count(), 1 + 3);
    // moea: the same, with run.json.
    let m = dir.path().join("moea");
    let o = run(&[
        "moea",
        "--problem",
        "zdt1",
        "--pop",
        "10",
        "--gens",
        "50",
        "--out",
        m.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(130));
    let info = json(m.join("run.json"));
    assert_eq!(
        (info["complete"].clone(), info["generations"].clone()),
        (false.into(), 3.into())
    );
    let history = std::fs::read_to_string(m.join("history.csv")).unwrap();
    assert_eq!(history.lines().count(), 1 + 3 * 10);
    // study: study.json says so first.
    let s = dir.path().join("study");
    let o = run(&[
        "study",
        "--pop",
        "8",
        "--gens",
        "10",
        "--out",
        s.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(130));
    let study = std::fs::read_to_string(s.join("study.json")).unwrap();
    assert!(
        study.starts_with("{\n  \"complete\": false,\n  \"stop_reason\": \"interrupted"),
        "{}",
        &study[..80]
    );
    assert_eq!(
        json(s.join("study.json"))["optimisation"]["generations_run"],
        3
    );
    // A complete run says "complete": true.
    let o = kandc(&[
        "optimize",
        "--pop",
        "8",
        "--gens",
        "2",
        "--out",
        opt.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert_eq!(json(opt.join("chosen.json"))["complete"], true);
}
