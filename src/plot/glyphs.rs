//! Text on raster figures, laid out glyph by glyph with each glyph's side bearing and kerning,
//! and set on the font's baseline. plotters' own `ab_glyph` text drops the bearings, so a
//! "1" or a "." sits against its left neighbour ("km/ h", "1 4.2"), and it sets the baseline
//! about a fifth of the size too high for centred labels. Everything but text is the bitmap
//! backend's own.

use ab_glyph::{Font, FontRef, PxScale, ScaleFont};
use plotters::prelude::*;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
};

/// The figures' one typeface (DejaVu Sans, embedded), also registered with plotters.
pub(super) const FONT_BYTES: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// A bitmap backend whose text is drawn by [`GlyphBackend::draw_text`].
pub(super) struct GlyphBackend<'a> {
    inner: BitMapBackend<'a>,
    font: FontRef<'static>,
}

impl<'a> GlyphBackend<'a> {
    /// Draws into `rgb`, 8-bit RGB of `size` pixels.
    pub(super) fn with_buffer(
        rgb: &'a mut [u8],
        size: (u32, u32),
    ) -> Result<GlyphBackend<'a>, String> {
        Ok(GlyphBackend {
            inner: BitMapBackend::with_buffer(rgb, size),
            font: FontRef::try_from_slice(FONT_BYTES).map_err(|e| format!("the font: {e}"))?,
        })
    }

    /// Each glyph's id and pen position (x, from the text's start) and the text's advance
    /// width, px, at `size_px` (ascent to descent, as plotters sizes text).
    fn layout(&self, text: &str, size_px: f32) -> (Vec<(ab_glyph::GlyphId, f32)>, f32) {
        let font = self.font.as_scaled(PxScale::from(size_px));
        let mut pen = 0.0;
        let mut prev = None;
        let mut glyphs = Vec::with_capacity(text.len());
        for c in text.chars() {
            let id = font.glyph_id(c);
            if let Some(p) = prev {
                pen += font.kern(p, id);
            }
            glyphs.push((id, pen));
            pen += font.h_advance(id);
            prev = Some(id);
        }
        (glyphs, pen)
    }
}

type Error = DrawingErrorKind<<BitMapBackend<'static> as DrawingBackend>::ErrorType>;

impl DrawingBackend for GlyphBackend<'_> {
    type ErrorType = <BitMapBackend<'static> as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), Error> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), Error> {
        self.inner.present()
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result<(), Error> {
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), Error> {
        self.inner.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), Error> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), Error> {
        self.inner.draw_path(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), Error> {
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), Error> {
        self.inner.fill_polygon(vert, style)
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        (iw, ih): (u32, u32),
        src: &[u8],
    ) -> Result<(), Error> {
        self.inner.blit_bitmap(pos, (iw, ih), src)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), Error> {
        let size_px = style.size() as f32;
        let (_, width_px) = self.layout(text, size_px);
        Ok((width_px.ceil() as u32, size_px.ceil() as u32))
    }

    /// The text's box is its advance width by its size (ascent to descent); the anchor picks
    /// a point of that box, and the baseline lies the font's ascent below its top.
    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), Error> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let size_px = style.size() as f32;
        let (glyphs, width_px) = self.layout(text, size_px);
        let font = self.font.as_scaled(PxScale::from(size_px));
        let dx = match style.anchor().h_pos {
            HPos::Left => 0.0,
            HPos::Center => -width_px / 2.0,
            HPos::Right => -width_px,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0.0,
            VPos::Center => -size_px / 2.0,
            VPos::Bottom => -size_px,
        };
        let baseline = dy + font.ascent();
        let transform = style.transform();
        let (w, h) = self.get_size();
        let mut pixels = Vec::new();
        for (id, pen) in glyphs {
            let glyph = id.with_scale_and_position(
                PxScale::from(size_px),
                ab_glyph::point(dx + pen, baseline),
            );
            let Some(outline) = font.outline_glyph(glyph) else {
                continue;
            };
            let min = outline.px_bounds().min;
            outline.draw(|x, y, coverage| {
                let (x, y) = (x as i32 + min.x as i32, y as i32 + min.y as i32);
                pixels.push((transform.transform(x, y), coverage));
            });
        }
        for ((x, y), coverage) in pixels {
            let (x, y) = (pos.0 + x, pos.1 + y);
            if x >= 0 && y >= 0 && (x as u32) < w && (y as u32) < h && coverage > 0.0 {
                let c = BackendColor {
                    alpha: color.alpha * coverage.min(1.0) as f64,
                    rgb: color.rgb,
                };
                self.inner.draw_pixel((x, y), c)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The ink's columns and rows (min x, max x, max y) of `text` drawn at `pos`, top-left
    /// anchored, `size_px` high, on a white 200 × 100 image.
    fn ink(text: &str, pos: (i32, i32), size_px: f64) -> (i32, i32, i32) {
        let (w, h) = (200u32, 100u32);
        let mut rgb = vec![255u8; (w * h * 3) as usize];
        {
            let root = GlyphBackend::with_buffer(&mut rgb, (w, h))
                .unwrap()
                .into_drawing_area();
            let style = ("sans-serif", size_px).into_font().color(&BLACK);
            root.draw_text(text, &style, pos).unwrap();
        }
        let dark = |x: u32, y: u32| rgb[((y * w + x) * 3) as usize] < 128;
        let pixels: Vec<(i32, i32)> = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .filter(|&(x, y)| dark(x, y))
            .map(|(x, y)| (x as i32, y as i32))
            .collect();
        let min_x = pixels.iter().map(|p| p.0).min().unwrap();
        let max_x = pixels.iter().map(|p| p.0).max().unwrap();
        let max_y = pixels.iter().map(|p| p.1).max().unwrap();
        (min_x, max_x, max_y)
    }

    #[test]
    fn glyphs_keep_their_side_bearing_and_sit_on_the_baseline() {
        let font = FontRef::try_from_slice(FONT_BYTES).unwrap();
        let scaled = font.as_scaled(PxScale::from(40.0));
        let one = scaled.glyph_id('1');
        // The font's own metrics are the reference: "1" starts its left side bearing after
        // the pen (several pixels at 40 px), and a digit's foot is on the baseline, the
        // ascent below the top of the text's box. One pixel covers rounding and antialiasing.
        let bearing_px = scaled.h_side_bearing(one);
        assert!(bearing_px > 3.0, "{bearing_px}");
        let (min_x, _, max_y) = ink("1", (20, 10), 40.0);
        assert!(
            (min_x as f32 - (20.0 + bearing_px)).abs() <= 1.0,
            "{min_x} {bearing_px}"
        );
        let baseline_px = 10.0 + scaled.ascent();
        assert!(
            (max_y as f32 + 1.0 - baseline_px).abs() <= 1.0,
            "{max_y} {baseline_px}"
        );
        // "1.1": the second "1" starts one advance of "1" and one of "." after the first.
        let (first, last, _) = ink("1.1", (20, 10), 40.0);
        let (_, alone_last, _) = ink("1", (20, 10), 40.0);
        let dot = scaled.glyph_id('.');
        let shift = scaled.h_advance(one)
            + scaled.h_advance(dot)
            + scaled.kern(one, dot)
            + scaled.kern(dot, one);
        assert_eq!(first, min_x);
        assert!(
            ((last - alone_last) as f32 - shift).abs() <= 1.0,
            "{last} {alone_last} {shift}"
        );
    }
}
