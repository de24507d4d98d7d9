//! Numbers in messages: the shortest text that reads back as the same `f64`, in exponent
//! form when it is large or small (`1e300`, not the 301 digits of `format!("{}", 1e300)`).

/// `x` as the shortest round-trip text, with an exponent beyond 1e16 and below 1e-5
/// (Rust's `{:?}` of `f64`): `0.25`, `3000.0`, `1e300`, `2e-12`, `NaN`, `inf`.
///
/// ```
/// assert_eq!(tablegen::number::num(1e300), "1e300");
/// assert_eq!(tablegen::number::num(0.25), "0.25");
/// ```
pub fn num(x: f64) -> String {
    format!("{x:?}")
}
