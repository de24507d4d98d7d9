//! SIGINT and SIGTERM while a large table is written, and stale temporaries of killed runs.

use super::*;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A sweep that is quick to compute (a coarse grid) but writes a large table: 20
/// eccentricities x 5000 frequencies = 100000 rows, about 40 MB of CSV, so its
/// temporaries exist for a good fraction of a second.
fn large_config() -> String {
    let ecc: Vec<String> = (0..20)
        .map(|i| format!("{}", 0.05 + 0.04 * i as f64))
        .collect();
    let fr: Vec<String> = (0..5000)
        .map(|i| format!("{}", 0.1 + 0.001 * i as f64))
        .collect();
    format!(
        "[bearing]\ntype = \"plain\"\nlength-to-diameter = 1.0\n\n[sweep]\n\
         eccentricity = [{}]\nfrequency-ratio = [{}]\n\n[solver]\ncavitation = \"reynolds\"\n\
         grid = {{ circumferential = 24, axial = 6 }}\n\n[output]\nname = \"large\"\n",
        ecc.join(", "),
        fr.join(", ")
    )
}

/// How long the test waits for the sweep to start writing.
const WRITE_WAIT: Duration = Duration::from_secs(60);

/// Start a sweep of the large config into `out`, wait until one of its temporaries
/// exists, send `signal` (`INT` or `TERM`) with the `kill` command, and return the exit
/// code.
fn interrupt_while_writing(dir: &Path, out: &Path, signal: &str) -> Option<i32> {
    let config = write_file(dir, "large.toml", &large_config());
    fs::create_dir_all(out).unwrap();
    let mut child = {
        let _no_open_hdf5_file = FORK_GUARD.read().unwrap_or_else(|e| e.into_inner());
        Command::new(BIN)
            .args(["sweep".as_ref(), config.as_os_str(), "-o".as_ref()])
            .arg(out)
            .args(["--no-progress", "-j", "1"])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("start bearing-tables")
    };
    let start = Instant::now();
    while temporaries(out).is_empty() {
        assert!(
            start.elapsed() < WRITE_WAIT && child.try_wait().unwrap().is_none(),
            "the sweep ended (or took too long) before a temporary appeared"
        );
        std::thread::sleep(Duration::from_millis(1));
    }
    let pid = child.id().to_string();
    let killed = Command::new("kill")
        .args([&format!("-{signal}"), &pid])
        .status();
    assert!(killed.unwrap().success(), "kill -{signal} {pid}");
    child.wait().unwrap().code()
}

#[test]
fn sigint_and_sigterm_while_writing_exit_130_and_143_and_leave_no_temporary() {
    for (signal, code) in [("INT", 130), ("TERM", 143)] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out");
        let got = interrupt_while_writing(dir.path(), &out, signal);
        assert_eq!(got, Some(code), "exit code after SIG{signal}");
        assert_eq!(temporaries(&out), Vec::<String>::new(), "after SIG{signal}");
        let finals = ["large.h5", "large.csv"].map(|n| out.join(n).exists());
        assert_eq!(finals, [false, false], "no table was renamed into place");
    }
}

#[test]
fn the_next_sweep_removes_a_dead_process_temporary_and_keeps_a_live_one() {
    let dir = tempfile::tempdir().unwrap();
    let config = write_file(dir.path(), "small.toml", SMALL_CONFIG);
    let out = dir.path().join("out");
    fs::create_dir_all(&out).unwrap();
    let mut child = Command::new("true").spawn().unwrap();
    let dead = child.id();
    child.wait().unwrap();
    let live = std::process::id();
    let stale = write_file(&out, &format!(".small.h5.tmp-{dead}-0"), "stale");
    let kept = [
        write_file(&out, &format!(".small.csv.tmp-{live}-0"), "a live run's"),
        write_file(
            &out,
            &format!(".small.h5.tmp-{dead}-0.bak"),
            "not the pattern",
        ),
        write_file(&out, &format!("small.h5.tmp-{dead}-0"), "not hidden"),
    ];
    sweep(&config, &out, &[]).expect_code(0);
    assert!(!stale.exists(), "the dead process's temporary was removed");
    for k in &kept {
        assert!(k.exists(), "{} must stay", k.display());
    }
}
