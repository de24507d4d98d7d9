//! What the user reads: `--help` of every command and bench, and counts in messages
//! (singular for one).

use super::*;

/// The options that `--help` of each subcommand must mention (besides `--help`).
const SUBCOMMAND_OPTIONS: &[(&str, &[&str])] = &[
    (
        "sweep",
        &[
            "<CONFIG>",
            "-o",
            "--output-dir",
            "-j",
            "--threads",
            "--no-progress",
        ],
    ),
    (
        "compare",
        &["<REFERENCE>", "<CANDIDATE>", "--rtol", "--atol", "--tol"],
    ),
];

/// The subcommands listed under `Commands:` in the top-level help.
fn listed_subcommands(help: &str) -> Vec<String> {
    help.lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(str::to_string)
        .collect()
}

#[test]
fn help_lists_every_command_and_option() {
    let top = run(["--help"]);
    top.expect_code(0);
    for w in ["Usage: bearing-tables", "--help", "--version"] {
        assert!(top.stdout.contains(w), "--help lacks {w}:\n{}", top.stdout);
    }
    let listed = listed_subcommands(&top.stdout);
    for (command, _) in SUBCOMMAND_OPTIONS {
        assert!(
            listed.iter().any(|c| c == command),
            "--help does not list {command}:\n{}",
            top.stdout
        );
    }
    run(["help"]).expect_code(0);
    // Every listed subcommand has a working help, through both spellings.
    for command in &listed {
        let options = SUBCOMMAND_OPTIONS
            .iter()
            .find(|(c, _)| c == command)
            .map_or(&[][..], |(_, o)| *o);
        for args in [[command.as_str(), "--help"], ["help", command.as_str()]] {
            let r = run(args);
            r.expect_code(0);
            let usage = format!("Usage: bearing-tables {command}");
            for w in options.iter().chain(&["--help", usage.as_str()]) {
                assert!(
                    r.stdout.contains(w),
                    "`bearing-tables {}` does not mention {w}:\n{}",
                    args.join(" "),
                    r.stdout
                );
            }
        }
    }
    let r = run(["--version"]);
    r.expect_code(0);
    assert_eq!(
        r.stdout.trim(),
        format!("bearing-tables {}", env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn bench_help_describes_every_bench() {
    let r = run(["bench", "--help"]);
    r.expect_code(0);
    for w in [
        "Lund & Thomsen",
        "5-pad tilting-pad",
        "configs/active_tpjb_4pad_lbp.toml",
        "40-point Sommerfeld sweep",
        "extra excitation frequency",
        "gain-frequency points",
    ] {
        assert!(
            r.stdout.contains(w),
            "bench --help lacks {w:?}:\n{}",
            r.stdout
        );
    }
}

#[test]
fn counts_in_messages_are_singular_for_one() {
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("one.toml");
    fs::write(
        &config,
        "[bearing]\ntype = \"plain\"\nlength-to-diameter = 0.5\n[sweep]\neccentricity = [0.5]\n\
         [solver]\ngrid = { circumferential = 24, axial = 7 }\n[output]\nname = \"one\"\n",
    )
    .unwrap();
    let out = tmp.path().join("out");
    let r = sweep(&config, &out, &["-j", "1"]);
    r.expect_code(0);
    for w in ["1 equilibrium point x", "x 1 frequency in", "1 thread)"] {
        assert!(r.stdout.contains(w), "no {w:?} in {}", r.stdout);
    }
    for w in ["1 frequencies", "1 threads", "1 equilibrium points"] {
        assert!(!r.stdout.contains(w), "{w:?} in {}", r.stdout);
    }
    // Plural from two.
    let r = sweep(&config, &out, &["-j", "2"]);
    r.expect_code(0);
    assert!(r.stdout.contains("2 threads)"), "{}", r.stdout);
}
