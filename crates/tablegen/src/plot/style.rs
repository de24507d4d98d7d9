//! The look of each curve: colour, marker shape and dash, distinct for any number of
//! curves.
//!
//! The first ten curves take the "tab10" palette with round markers and solid lines. Later
//! curves take colours generated along the colour wheel (hues a golden angle apart, in
//! three lightness bands, so no two are alike), and every further group of ten changes the
//! marker shape and the dash, so that curves stay apart even where colours come close.

/// An sRGB colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

/// The "tab10" palette.
pub const PALETTE: [Rgb; 10] = [
    Rgb(31, 119, 180),
    Rgb(255, 127, 14),
    Rgb(44, 160, 44),
    Rgb(214, 39, 40),
    Rgb(148, 103, 189),
    Rgb(140, 86, 75),
    Rgb(227, 119, 194),
    Rgb(127, 127, 127),
    Rgb(188, 189, 34),
    Rgb(23, 190, 207),
];

/// Marker shapes, in the order the groups of ten curves take them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    Circle,
    Square,
    Triangle,
    Diamond,
}

const MARKERS: [Marker; 4] = [
    Marker::Circle,
    Marker::Square,
    Marker::Triangle,
    Marker::Diamond,
];

/// The look of one curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CurveStyle {
    pub color: Rgb,
    pub marker: Marker,
    /// Dashed line (every group of ten curves after the first, alternately).
    pub dashed: bool,
}

/// The style of curve `i` (from 0).
pub fn curve_style(i: usize) -> CurveStyle {
    let group = i / PALETTE.len();
    let color = if group == 0 {
        PALETTE[i]
    } else {
        generated_color(i - PALETTE.len())
    };
    CurveStyle {
        color,
        marker: MARKERS[group % MARKERS.len()],
        dashed: group % 2 == 1,
    }
}

/// Colour `k` of the generated sequence: hue `k` golden angles around the wheel,
/// saturation 0.7, lightness cycling through 0.38, 0.50 and 0.62.
fn generated_color(k: usize) -> Rgb {
    const GOLDEN: f64 = 0.381_966_011_250_105;
    let hue = (0.07 + k as f64 * GOLDEN).fract();
    let lightness = [0.38, 0.5, 0.62][k % 3];
    hsl(hue, 0.7, lightness)
}

/// HSL (each 0..1) to sRGB.
fn hsl(h: f64, s: f64, l: f64) -> Rgb {
    let c = (1.0 - (2.0 * l - 1.0).abs()) * s;
    let hp = h * 6.0;
    let x = c * (1.0 - (hp % 2.0 - 1.0).abs());
    let (r, g, b) = match hp as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - c / 2.0;
    let byte = |v: f64| ((v + m) * 255.0).round().clamp(0.0, 255.0) as u8;
    Rgb(byte(r), byte(g), byte(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn styles_stay_distinct_beyond_the_palette() {
        let styles: Vec<CurveStyle> = (0..60).map(curve_style).collect();
        assert_eq!(styles[0].color, Rgb(31, 119, 180));
        for (i, a) in styles.iter().enumerate() {
            for b in &styles[..i] {
                assert_ne!(a, b, "curve {i} repeats a style");
            }
        }
        // The colours themselves do not repeat either.
        for (i, a) in styles.iter().enumerate() {
            for b in &styles[..i] {
                assert_ne!(a.color, b.color, "curve {i} repeats a colour");
            }
        }
        assert_eq!(styles[10].marker, Marker::Square);
        assert!(styles[10].dashed && !styles[20].dashed);
    }
}
