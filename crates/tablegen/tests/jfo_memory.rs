//! Issue 14: the memory estimate of a JFO plan (`config::budget::film_bytes`, which counts
//! each JFO land's sparse LU beside its Reynolds grids) against the memory a JFO sweep
//! takes, measured in this process: the growth of the peak resident set (`VmHWM` of
//! `/proc/self/status`) over the resident set before the sweep.
//!
//! One test in this binary, on one worker thread, so that nothing else allocates meanwhile.
//! Stated factor: the estimate is at least the measured peak and at most 3 times it (the
//! measurements of docs/jfo.md "Memory" put the rule 1.3 to 1.8 times above).

fn status_kib(field: &str) -> Option<u64> {
    let text = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = text.lines().find(|l| l.starts_with(field))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

const CONFIG: &str = r#"[bearing]
type = "plain"
length-to-diameter = 0.5
grooves = { count = 2, width-deg = 20.0, first-center-deg = 90.0 }
[sweep]
eccentricity = [0.6]
[solver]
cavitation = "jfo"
grid = { circumferential = 240, axial = 120 }
error-estimate = false
[output]
name = "memory"
"#;

#[test]
fn estimate_bounds_the_measured_peak_within_a_factor_3() {
    let (Some(before), Some(_)) = (status_kib("VmRSS:"), status_kib("VmHWM:")) else {
        eprintln!("no /proc/self/status: nothing measured");
        return;
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let (estimate, reynolds) = pool.install(|| {
        let plan = tablegen::parse(CONFIG).unwrap();
        let estimate = tablegen::config::budget::film_bytes(&plan);
        let r = tablegen::run(&plan, &|| {}).unwrap();
        assert!(r.failures.is_empty());
        let ss = tablegen::parse(&CONFIG.replace("\"jfo\"", "\"reynolds\"")).unwrap();
        (estimate, tablegen::config::budget::film_bytes(&ss))
    });
    let peak = status_kib("VmHWM:").unwrap();
    let measured = (peak - before.min(peak)) * 1024;
    eprintln!(
        "JFO estimate {estimate} bytes (Swift-Stieber's {reynolds}), measured peak growth {measured} bytes"
    );
    assert!(estimate > reynolds, "the LU is counted");
    assert!(
        estimate >= measured && estimate <= 3 * measured,
        "estimate {estimate} against measured {measured}"
    );
}
