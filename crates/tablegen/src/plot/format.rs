//! The text of a plot: axis labels from the table's units and descriptions, tick labels,
//! numbers with units (titles, legends), value ranges and logarithmic ticks, and fitting a
//! long label into the space it has (smaller font, then several lines).

/// A short form of a dataset description for an axis label: without a trailing
/// parenthetical remark and without what follows a first ": ". Very long descriptions
/// (beyond 160 characters) end in " ..." at a word boundary; shorter ones are kept whole
/// and fitted by [`fit_text`].
pub fn short_description(description: &str) -> String {
    let mut s = description.trim();
    if s.ends_with(')') {
        let mut depth = 0usize;
        for (i, c) in s.char_indices().rev() {
            match c {
                ')' => depth += 1,
                '(' => {
                    depth -= 1;
                    if depth == 0 {
                        if i > 0 {
                            s = s[..i].trim_end();
                        }
                        break;
                    }
                }
                _ => {}
            }
        }
    }
    if let Some(i) = s.find(": ") {
        s = &s[..i];
    }
    const MAX: usize = 160;
    if s.chars().count() > MAX {
        let cut: String = s.chars().take(MAX).collect();
        let cut = cut.rsplit_once(' ').map_or(cut.as_str(), |(a, _)| a);
        return format!("{cut} ...");
    }
    s.to_string()
}

/// The unit as an axis label shows it: `-` for a dimensionless value.
pub fn unit_text(unit: &str) -> &str {
    match unit.trim() {
        "" | "1" => "-",
        u => u,
    }
}

/// Axis label: the description (prefixed by the name unless it says it) and the unit in
/// brackets (`[-]` for a dimensionless value).
pub fn label(name: &str, unit: &str, description: &str) -> String {
    let short = short_description(description);
    let text = if short.is_empty() {
        name.to_string()
    } else if short.to_lowercase().contains(&name.to_lowercase()) {
        short
    } else {
        format!("{name}: {short}")
    };
    format!("{text} [{}]", unit_text(unit))
}

/// Tick label: the value rounded to 6 significant digits, in its shortest form, with an
/// exponent from 1e5 up and below 1e-3 (`1.4e6`).
pub fn tick(v: &f64) -> String {
    let r: f64 = format!("{v:.5e}").parse().unwrap_or(*v);
    if r == 0.0 {
        "0".to_string()
    } else if r.abs() >= 1e5 || r.abs() < 1e-3 {
        format!("{r:e}")
    } else {
        format!("{r}")
    }
}

/// Tick label on an axis spanning `lo..hi`: as [`tick`], with values within 1e-9 of the
/// span of zero shown as `0` (not the `-2.77556e-17` of a rounding error).
pub fn tick_on(v: f64, (lo, hi): (f64, f64)) -> String {
    if v.abs() <= 1e-9 * (hi - lo).abs() {
        return "0".to_string();
    }
    tick(&v)
}

/// Tick values like those a linear axis over `lo..hi` shows (multiples of 1, 2 or 5
/// times a power of ten, 4 to 12 of them): to measure the tick labels' width.
pub fn linear_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    if !(span > 0.0) || !span.is_finite() {
        return vec![lo];
    }
    let base = 10f64.powf((span / 10.0).log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * base)
        .find(|st| span / st <= 12.0)
        .unwrap_or(10.0 * base);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// Units that take an SI prefix in [`value_with_unit`] (the first factor of the unit is
/// prefixed: `kN/m`, `MPa`, `µV/Pa`).
const PREFIXABLE: [&str; 8] = ["Pa", "N", "V", "W", "m", "s", "Hz", "J"];

/// A value for a title or legend: with its unit, in engineering form with an SI prefix
/// where the unit takes one (`5e6` Pa is `5 MPa`, `2400` rpm is `2400 rpm`), otherwise
/// as a tick label (`5e6`, `0.5`); dimensionless values have no unit.
pub fn value_with_unit(v: f64, unit: &str) -> String {
    let unit = unit.trim();
    if unit.is_empty() || unit == "1" || unit == "-" {
        return tick(&v);
    }
    let first = unit.split(['/', ' ']).next().unwrap_or("");
    let prefixable = PREFIXABLE.contains(&first) && !unit.contains('^');
    if !prefixable || v == 0.0 || !v.is_finite() {
        return format!("{} {unit}", tick(&v));
    }
    // Round to 6 significant digits first, so that 999999.9 becomes 1 M, not 1000 k.
    let r: f64 = format!("{v:.5e}").parse().unwrap_or(v);
    let e3 = (r.abs().log10() / 3.0).floor() as i32;
    let e3 = e3.clamp(-4, 3);
    let prefix = match e3 {
        -4 => "p",
        -3 => "n",
        -2 => "µ",
        -1 => "m",
        0 => "",
        1 => "k",
        2 => "M",
        _ => "G",
    };
    let mantissa = r / 10f64.powi(3 * e3);
    let m: f64 = format!("{mantissa:.5e}").parse().unwrap_or(mantissa);
    format!("{m} {prefix}{unit}")
}

/// Value range with a margin of `pad` of its width on each side (in log space for a log
/// axis); a single value gets a range around it.
pub fn padded_range(values: impl Iterator<Item = f64>, log: bool, pad: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo <= hi) {
        return None;
    }
    if log {
        let (l, h) = (lo.log10(), hi.log10());
        let d = if h > l { pad * (h - l) } else { 0.1 };
        Some((10f64.powf(l - d), 10f64.powf(h + d)))
    } else {
        let d = if hi > lo {
            pad * (hi - lo)
        } else {
            (0.1 * lo.abs()).max(0.5)
        };
        Some((lo - d, hi + d))
    }
}

/// Tick values of a logarithmic axis over `lo..hi` (0 < lo < hi): labelled ticks at
/// 1, 2 and 5 (or 1 to 9, or only 1) times powers of ten, whichever first gives at least
/// four in the range (powers of ten spread out over many decades), and light grid lines at
/// 1 to 9 times powers of ten when the range spans at most 8 decades.
pub fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let (k0, k1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let decades = (k1 - k0).max(1);
    let within = |mantissas: &[f64], step: i32| -> Vec<f64> {
        let mut v = Vec::new();
        let mut k = k0;
        while k <= k1 {
            for &m in mantissas {
                let x: f64 = format!("{m}e{k}").parse().unwrap_or(f64::NAN);
                if x >= lo && x <= hi {
                    v.push(x);
                }
            }
            k += step;
        }
        v
    };
    let all: &[f64] = &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0];
    let light = if decades <= 8 {
        within(all, 1)
    } else {
        Vec::new()
    };
    if decades > 8 {
        return (within(&[1.0], (decades + 7) / 8), light);
    }
    for mantissas in [&[1.0][..], &[1.0, 2.0, 5.0][..]] {
        let bold = within(mantissas, 1);
        if bold.len() >= 4 {
            return (bold, light);
        }
    }
    let bold = within(all, 1);
    if bold.len() >= 2 {
        return (bold, light);
    }
    // Less than a factor of two: five values evenly spaced in log, rounded.
    let bold = (0..5)
        .map(|i| {
            let x = lo * (hi / lo).powf(f64::from(i) / 4.0);
            format!("{x:.1e}").parse().unwrap_or(x)
        })
        .filter(|x| *x >= lo && *x <= hi)
        .collect();
    (bold, Vec::new())
}

/// A text fitted into a length: the font size and the lines.
#[derive(Debug, Clone, PartialEq)]
pub struct Fitted {
    pub size: f64,
    pub lines: Vec<String>,
}

/// Fit `text` into `length` pixels: at the largest of `sizes` (descending) at which it
/// fits on one line, else wrapped at spaces into as few lines as fit (at most
/// `max_lines`) at the largest size, else the smallest size wrapped into `max_lines`
/// lines, the last ending in " ..." if even that is not enough. `width(text, size)` is
/// the drawn width in pixels.
pub fn fit_text(
    text: &str,
    length: f64,
    sizes: &[f64],
    max_lines: usize,
    width: &dyn Fn(&str, f64) -> f64,
) -> Fitted {
    let smallest = sizes.last().copied().unwrap_or(10.0);
    for &size in sizes {
        if width(text, size) <= length {
            return Fitted {
                size,
                lines: vec![text.to_string()],
            };
        }
    }
    for lines in 2..=max_lines.max(1) {
        for &size in sizes {
            let wrapped = wrap(text, length, size, width);
            if wrapped.len() <= lines {
                return Fitted {
                    size,
                    lines: wrapped,
                };
            }
        }
    }
    let mut wrapped = wrap(text, length, smallest, width);
    if wrapped.len() > max_lines.max(1) {
        wrapped.truncate(max_lines.max(1));
        if let Some(last) = wrapped.last_mut() {
            last.push_str(" ...");
        }
    }
    Fitted {
        size: smallest,
        lines: wrapped,
    }
}

/// Greedy wrap of `text` at spaces into lines no wider than `length` (a single word wider
/// than that gets a line of its own).
fn wrap(text: &str, length: f64, size: f64, width: &dyn Fn(&str, f64) -> f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let candidate = if line.is_empty() {
            word.to_string()
        } else {
            format!("{line} {word}")
        };
        if width(&candidate, size) <= length || line.is_empty() {
            line = candidate;
        } else {
            lines.push(std::mem::replace(&mut line, word.to_string()));
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels() {
        assert_eq!(
            label(
                "sommerfeld",
                "1",
                "Sommerfeld number S = mu N L D (R/C)^2 / W (prescribed; load along x)"
            ),
            "Sommerfeld number S = mu N L D (R/C)^2 / W [-]"
        );
        assert_eq!(
            label(
                "attitude_deg",
                "deg",
                "attitude angle: from the load line (x) to the line of centres, in the direction \
                 of rotation (deg)"
            ),
            "attitude_deg: attitude angle [deg]"
        );
        assert_eq!(
            label(
                "kxy",
                "1",
                "stiffness kxy C / W (force along x per displacement along y)"
            ),
            "stiffness kxy C / W [-]"
        );
        assert_eq!(
            label("freq_ratio", "1", "excitation frequency / running speed"),
            "freq_ratio: excitation frequency / running speed [-]"
        );
    }

    #[test]
    fn ticks() {
        assert_eq!(log_ticks(0.09, 2.1).0, vec![0.1, 0.2, 0.5, 1.0, 2.0]);
        assert_eq!(
            log_ticks(0.01, 1000.0).0,
            vec![0.01, 0.1, 1.0, 10.0, 100.0, 1000.0]
        );
        assert_eq!(
            log_ticks(1.3, 9.5).0,
            vec![2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
        );
        assert!(log_ticks(1.31, 1.52).0.len() >= 2);
        assert_eq!(tick(&0.30000000000000004), "0.3");
        assert_eq!(tick(&0.0), "0");
        assert_eq!(tick(&1_400_000.0), "1.4e6");
        assert_eq!(tick(&-2.5e-4), "-2.5e-4");
        assert_eq!(tick(&40_000.0), "40000");
        assert_eq!(tick_on(-2.7755575615628914e-17, (-0.3, 0.7)), "0");
        assert_eq!(tick_on(0.2, (-0.3, 0.7)), "0.2");
        let t = linear_ticks(-0.25, 0.75);
        assert!((4..=12).contains(&t.len()) && t.contains(&0.0), "{t:?}");
    }

    #[test]
    fn values_with_units_use_si_prefixes_or_exponents() {
        assert_eq!(value_with_unit(5e6, "Pa"), "5 MPa");
        assert_eq!(value_with_unit(2.5e5, "Pa"), "250 kPa");
        assert_eq!(value_with_unit(999_999.99, "Pa"), "1 MPa");
        assert_eq!(value_with_unit(0.0, "Pa"), "0 Pa");
        assert_eq!(value_with_unit(2e-6, "V/Pa"), "2 µV/Pa");
        assert_eq!(value_with_unit(1500.0, "V s/m"), "1.5 kV s/m");
        assert_eq!(value_with_unit(2400.0, "rpm"), "2400 rpm");
        assert_eq!(value_with_unit(5e6, "1"), "5e6");
        assert_eq!(value_with_unit(0.5, "1"), "0.5");
        assert_eq!(value_with_unit(2.0, ""), "2");
        assert_eq!(value_with_unit(1e-5, "m^3/s"), "1e-5 m^3/s");
    }

    #[test]
    fn long_text_shrinks_then_wraps_and_stays_whole() {
        // Every character 0.5 size wide.
        let width = |t: &str, size: f64| t.chars().count() as f64 * 0.5 * size;
        let sizes = [15.0, 14.0, 13.0, 12.0, 11.0, 10.0];
        let f = fit_text("short label", 200.0, &sizes, 3, &width);
        assert_eq!((f.size, f.lines.len()), (15.0, 1));
        // 30 characters: 225 px at 15, 195 px at 13.
        let text = "abcde fghij klmno pqrst uvwxyz";
        let f = fit_text(text, 200.0, &sizes, 3, &width);
        assert_eq!((f.size, f.lines.clone()), (13.0, vec![text.to_string()]));
        // Too long for one line at 10 px: two lines, largest size that fits in two.
        let long = "word ".repeat(20);
        let f = fit_text(long.trim(), 200.0, &sizes, 3, &width);
        assert!(f.lines.len() >= 2 && f.lines.len() <= 3, "{f:?}");
        assert!(f.lines.iter().all(|l| width(l, f.size) <= 200.0), "{f:?}");
        assert_eq!(f.lines.join(" "), long.trim(), "nothing cut off");
    }
}
