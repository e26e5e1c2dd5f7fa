//! The colours every output draws the character in: the renderer's
//! pictures and the glTF export's materials.

/// The colours, as sRGB bytes with straight alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Palette {
    pub paper: [u8; 4],
    pub ink: [u8; 4],
    /// The far-side limbs: lighter than `ink`.
    pub far: [u8; 4],
    pub trail: [u8; 4],
    pub ground: [u8; 4],
}

impl Default for Palette {
    fn default() -> Self {
        Palette {
            paper: [247, 243, 232, 255],
            ink: [38, 38, 46, 255],
            far: [150, 150, 162, 255],
            trail: [178, 197, 222, 255],
            ground: [112, 101, 86, 255],
        }
    }
}

impl Palette {
    /// The colour of each [`Shade`](crate::Shade), by its index.
    pub fn by_shade(&self) -> [[u8; 4]; 5] {
        [self.ink, self.far, self.trail, self.ground, self.fill()]
    }

    /// The light fill under a terrain stroke: one eighth of the way from
    /// the paper to the ground line's colour (a blend the GIF palette
    /// already holds, so a GIF shows it exactly).
    pub fn fill(&self) -> [u8; 4] {
        let mix = |p: u8, g: u8| (f32::from(p) * 0.875 + f32::from(g) * 0.125).round() as u8;
        let (p, g) = (self.paper, self.ground);
        [mix(p[0], g[0]), mix(p[1], g[1]), mix(p[2], g[2]), p[3]]
    }

    /// Every colour drawn, paper first (the terrain's [`Palette::fill`] is
    /// a blend of two of them).
    pub fn all(&self) -> [[u8; 4]; 5] {
        [self.paper, self.ink, self.far, self.trail, self.ground]
    }
}
