//! Numbers in messages: the shortest text that reads back as the same `f64`, in exponent
//! form when it is large or small (`1e300`, not the 301 digits of `format!("{}", 1e300)`).

/// `x` as the shortest round-trip text, in exponent form from 1e6 up and below 1e-4:
/// `0.25`, `3000`, `1e6`, `1e300`, `2e-12`, `NaN`, `inf`.
///
/// ```
/// use tablegen::number::num;
/// assert_eq!(num(1e300), "1e300");
/// assert_eq!(num(-2.5e-12), "-2.5e-12");
/// assert_eq!(num(0.25), "0.25");
/// assert_eq!(num(3000.0), "3000");
/// assert_eq!(num(f64::NAN), "NaN");
/// ```
pub fn num(x: f64) -> String {
    let a = x.abs();
    if a.is_finite() && a != 0.0 && !(1e-4..1e6).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}
