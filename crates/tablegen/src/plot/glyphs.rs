//! Text of bitmap images drawn glyph by glyph on a common baseline.
//!
//! plotters 0.3.7 places each glyph of a bitmap text by its own rounded bounding box
//! (`size / 2 + top` truncated towards zero), which lifts short glyphs off the baseline: a
//! decimal point rendered as a raised dot ("0·5"). [`StraightText`] wraps a backend and
//! draws text itself: every glyph of a string at its outline's pixel offset from one
//! baseline, with kerning, in the bundled font. Everything else goes to the wrapped
//! backend unchanged.

use ab_glyph::{Font, FontRef, PxScale, ScaleFont};
use plotters_backend::text_anchor::Pos;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontFamily, FontStyle, FontTransform,
};

/// The font of every text of a plot: DejaVu Sans, bundled so that no system font or
/// fontconfig is needed (assets/fonts/README.md).
pub(super) static FONT: &[u8] = include_bytes!("../../../../assets/fonts/DejaVuSans.ttf");

/// A backend whose text is drawn by [`draw_glyphs`].
pub(super) struct StraightText<B> {
    inner: B,
    font: FontRef<'static>,
}

impl<B> StraightText<B> {
    pub(super) fn new(inner: B, font: FontRef<'static>) -> StraightText<B> {
        StraightText { inner, font }
    }
}

/// A text style whose `draw` is [`draw_glyphs`]; everything else is the wrapped style's.
struct Straight<'a, T> {
    style: &'a T,
    font: &'a FontRef<'static>,
}

impl<T: BackendTextStyle> BackendTextStyle for Straight<'_, T> {
    type FontError = T::FontError;
    fn color(&self) -> BackendColor {
        self.style.color()
    }
    fn size(&self) -> f64 {
        self.style.size()
    }
    fn transform(&self) -> FontTransform {
        self.style.transform()
    }
    fn style(&self) -> FontStyle {
        self.style.style()
    }
    fn anchor(&self) -> Pos {
        self.style.anchor()
    }
    fn family(&self) -> FontFamily<'_> {
        self.style.family()
    }
    fn layout_box(&self, text: &str) -> Result<((i32, i32), (i32, i32)), Self::FontError> {
        self.style.layout_box(text)
    }
    fn draw<E, F: FnMut(i32, i32, BackendColor) -> Result<(), E>>(
        &self,
        text: &str,
        pos: BackendCoord,
        draw: F,
    ) -> Result<Result<(), E>, Self::FontError> {
        Ok(draw_glyphs(
            self.font,
            self.style.size(),
            self.style.color(),
            text,
            pos,
            draw,
        ))
    }
}

/// Draw `text` at `size` (plotters' size: the font's pixel height) with the top of its
/// layout box (height `size / 1.24`, as plotters lays text out) at `pos`: the capitals
/// centred in the box, every glyph on one baseline.
fn draw_glyphs<E>(
    font: &FontRef<'static>,
    size: f64,
    color: BackendColor,
    text: &str,
    pos: BackendCoord,
    mut draw: impl FnMut(i32, i32, BackendColor) -> Result<(), E>,
) -> Result<(), E> {
    let scale = PxScale::from(size as f32);
    let scaled = font.as_scaled(scale);
    let cap = scaled
        .outline_glyph(scaled.scaled_glyph('H'))
        .map_or(0.63 * size, |g| f64::from(-g.px_bounds().min.y));
    let baseline = (0.5 * size / 1.24 + 0.5 * cap).round() as i32;
    let mut x = 0f32;
    let mut prev = None;
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        if let Some(p) = prev {
            x += scaled.kern(p, id);
        }
        prev = Some(id);
        let glyph = id.with_scale_and_position(scale, ab_glyph::point(x.round(), 0.0));
        x += scaled.h_advance(id);
        let Some(outline) = scaled.outline_glyph(glyph) else {
            continue;
        };
        let b = outline.px_bounds();
        let (x0, y0) = (b.min.x as i32, b.min.y as i32 + baseline);
        let mut pixels = Vec::new();
        outline.draw(|gx, gy, coverage| pixels.push((gx, gy, coverage)));
        for (gx, gy, coverage) in pixels {
            let shade = BackendColor {
                alpha: color.alpha * f64::from(coverage.min(1.0)),
                rgb: color.rgb,
            };
            draw(pos.0 + x0 + gx as i32, pos.1 + y0 + gy as i32, shade)?;
        }
    }
    Ok(())
}

type Drawn<B> = Result<(), DrawingErrorKind<<B as DrawingBackend>::ErrorType>>;

impl<B: DrawingBackend> DrawingBackend for StraightText<B> {
    type ErrorType = B::ErrorType;
    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Drawn<B> {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Drawn<B> {
        self.inner.present()
    }
    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Drawn<B> {
        self.inner.draw_pixel(point, color)
    }
    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Drawn<B> {
        self.inner.draw_line(from, to, style)
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Drawn<B> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Drawn<B> {
        self.inner.draw_path(path, style)
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Drawn<B> {
        self.inner.draw_circle(center, radius, style, fill)
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Drawn<B> {
        self.inner.fill_polygon(vert, style)
    }
    fn draw_text<T: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &T,
        pos: BackendCoord,
    ) -> Drawn<B> {
        let straight = Straight {
            style,
            font: &self.font,
        };
        self.inner.draw_text(text, &straight, pos)
    }
    fn estimate_text_size<T: BackendTextStyle>(
        &self,
        text: &str,
        style: &T,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        self.inner.estimate_text_size(text, style)
    }
    fn blit_bitmap(&mut self, pos: BackendCoord, size: (u32, u32), src: &[u8]) -> Drawn<B> {
        self.inner.blit_bitmap(pos, size, src)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lowest row a text covers (coverage above a quarter).
    fn bottom(text: &str, size: f64) -> i32 {
        let font = FontRef::try_from_slice(FONT).unwrap();
        let black = BackendColor {
            alpha: 1.0,
            rgb: (0, 0, 0),
        };
        let mut low = i32::MIN;
        draw_glyphs(&font, size, black, text, (0, 0), |_, y, c| {
            if c.alpha > 0.25 {
                low = low.max(y);
            }
            Ok::<(), ()>(())
        })
        .unwrap();
        low
    }

    #[test]
    fn a_decimal_point_sits_on_the_baseline_of_the_digits() {
        for size in [10.0, 13.0, 15.0, 20.0, 26.0] {
            let (digit, point) = (bottom("0", size), bottom(".", size));
            assert!(
                (digit - point).abs() <= 1,
                "size {size}: the digit ends on row {digit}, the point on row {point}"
            );
        }
    }
}
