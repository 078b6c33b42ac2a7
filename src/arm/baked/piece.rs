//! A baked piece: where its polynomials hold, and their evaluation at run
//! time (stage 1 from the direction's angles, stage 2 from the nominal
//! angles it gives).

use super::super::extension::Patch;
use super::super::geometry::select;
use super::super::kernel::{kernel, packed_len, Kernel};
use super::{AIM, GIRDLE, NOMINAL, OUTPUTS, TWIST};
use glam::{Quat, Vec4};

/// How far (degrees of nominal angle) a patch's (θ, ψ) may lie outside it
/// and still count as in it: the two patches of a boundary agree there to
/// their fit tolerance.
pub(super) const MEMBERSHIP_MARGIN_DEG: f64 = 1e-3;

/// How far (degrees of direction angle) beyond its samples a piece's
/// polynomials are still trusted.
pub(super) const REACH_SLACK_DEG: f32 = 1e-3;

/// One fitted piece: a patch, or a part of one. Aligned to a cache line
/// (64 bytes), which makes it 256 bytes (from 240): a piece's address is its
/// index shifted rather than multiplied, on the chain of loads from the
/// grid to the polynomials, and its fields always fall on the same lines
/// (a Rust loop 0.6–2% faster on every set, singles and batches; `glm_peer`
/// within its noise, 0–1%).
#[derive(Clone, Debug)]
#[repr(align(64))]
pub(super) struct Piece {
    pub(super) patch: Patch,
    /// The piece's nominal rectangle (planes in the extension's turn)
    /// widened by [`MEMBERSHIP_MARGIN_DEG`]: the run time's membership test;
    /// its centre is also stage 2's origin.
    pub(super) nominal: NominalRectangle,
    /// Stage 1's inputs: `(u, v) = M · (e − e_c, wrap(p − p_c))`, an affine
    /// map fitted so that the piece's nominal rectangle lands near [−1, 1]²:
    /// it takes up the direction map's linear part and keeps the polynomial
    /// well conditioned.
    pub(super) centre: [f32; 2],
    pub(super) matrix: [[f32; 2]; 2],
    /// The direction angles its samples cover, widened by [`REACH_SLACK_DEG`]:
    /// e from `reach[0]` to `reach[1]`, p from `reach[2]` to `reach[3]`
    /// around `centre[1]`. Its polynomials are trusted only there.
    pub(super) reach: [f32; 4],
    /// Stage 2's inputs: the nominal angles less the rectangle's centre,
    /// scaled to [−1, 1] on the piece; stage 1 gives them directly, and the
    /// nominal angles are `centre + input · half_size` (degrees).
    pub(super) nominal_scale: [f32; 2],
    pub(super) half_size: [f32; 2],
    /// The membership test in stage 2's inputs: the nominal rectangle's
    /// half extents (its margin included) times `nominal_scale`.
    pub(super) input_extent: [f32; 2],
    /// The outputs at the piece's centre (θ, ψ, SC, AC, the tangent of half
    /// the twist): stage 2's polynomials give differences from
    /// them, which keeps f32's rounding small (stage 1's give the offsets
    /// of its inputs from the centre instead).
    pub(super) base: [f32; OUTPUTS],
    /// The fits' degrees and where their coefficients start in
    /// [`BakedMap::coefficients`](super::BakedMap::coefficients); `None` when no fit met the tolerances
    /// (the reference inversion answers).
    pub(super) fit: Option<Fit>,
    /// Whether the piece is part of a table cell (its answers lie in the
    /// table), and the whole turns (degrees) that bring its planes into the
    /// table rectangle's turn (`None` for a piece so wide that some of its
    /// planes would need another turn, which the wrapped test answers):
    /// kept, so that the table test of an answer on the piece needs neither
    /// the patch's kinds nor, nearly always, a wrap.
    pub(super) in_table: bool,
    pub(super) table_turn: Option<f32>,
}

// Four cache lines exactly (see above).
const _: () = assert!(std::mem::size_of::<Piece>() == 256);

/// Where a piece's polynomials are, of which degrees, and their compiled
/// evaluations: stage 1's (θ, ψ), then stage 2's girdle and twist.
#[derive(Clone, Copy, Debug)]
pub(super) struct Fit {
    pub(super) offset: usize,
    /// Where stage 2's girdle and twist coefficients start, after stage
    /// 1's (from the piece's first): kept, not recomputed per call.
    pub(super) girdle_offset: usize,
    pub(super) twist_offset: usize,
    pub(super) nominal: Kernel<NOMINAL>,
    pub(super) girdle: Kernel<GIRDLE>,
    pub(super) twist: Kernel<TWIST>,
}

impl Fit {
    /// The kernels of a degree pair per polynomial (`None` for a pair
    /// without one): stage 1's, the girdle's and the twist's (the twist,
    /// read by direction calls only, may need other degrees than the girdle).
    pub(super) fn new(
        nominal_degrees: (usize, usize),
        girdle_degrees: (usize, usize),
        twist_degrees: (usize, usize),
    ) -> Option<Fit> {
        let girdle_offset = packed_len::<NOMINAL>(nominal_degrees);
        Some(Fit {
            offset: 0,
            girdle_offset,
            twist_offset: girdle_offset + packed_len::<GIRDLE>(girdle_degrees),
            nominal: kernel::<NOMINAL>(nominal_degrees)?,
            girdle: kernel::<GIRDLE>(girdle_degrees)?,
            twist: kernel::<TWIST>(twist_degrees)?,
        })
    }
}

/// A piece's polynomial for the aim of the clavicle line SC → GH (rig
/// mode's): where its coefficients start in
/// [`BakedMap::aim_coefficients`](super::BakedMap::aim_coefficients) and
/// its compiled evaluation. Kept apart from the piece and its [`Fit`], with
/// its coefficients apart from theirs, so that arm calls, which never read
/// it, read the same memory as without it.
#[derive(Clone, Copy, Debug)]
pub(super) struct AimFit {
    pub(super) offset: usize,
    pub(super) kernel: Kernel<AIM>,
}

impl AimFit {
    /// The aim of `degrees` (its coefficients at `offset`), if it has a kernel.
    pub(super) fn new(degrees: (usize, usize), offset: usize) -> Option<AimFit> {
        Some(AimFit {
            offset,
            kernel: kernel::<AIM>(degrees)?,
        })
    }
}

/// A rectangle of nominal angles as its centre and half extents (degrees),
/// for a membership test without branches in f32.
#[derive(Clone, Copy, Debug)]
pub(super) struct NominalRectangle {
    pub(super) centre: [f32; 2],
    pub(super) half_extent: [f32; 2],
}

impl NominalRectangle {
    pub(super) fn new(
        elevation_deg: [f64; 2],
        plane_deg: [f64; 2],
        margin_deg: f64,
    ) -> NominalRectangle {
        let [e0, e1] = elevation_deg;
        let [p0, p1] = plane_deg;
        NominalRectangle {
            centre: [((e0 + e1) / 2.0) as f32, ((p0 + p1) / 2.0) as f32],
            half_extent: [
                ((e1 - e0) / 2.0 + margin_deg) as f32,
                ((p1 - p0) / 2.0 + margin_deg) as f32,
            ],
        }
    }

    /// Whether (θ, ψ) lies in the rectangle (ψ in any turn).
    #[inline(always)]
    pub(super) fn holds(&self, [theta, psi]: [f32; 2]) -> bool {
        self.holds_from_centre(theta, wrap_half_turn(psi - self.centre[1]))
    }

    /// [`NominalRectangle::holds`] for a ψ whose difference from the
    /// rectangle's centre, plus `turn` (whole turns), is already within a half
    /// turn wherever it can hold: the wrap's own result there, without its
    /// two selects (a piece's [`Piece::table_turn`] for answers on it).
    #[inline(always)]
    pub(super) fn holds_turned(&self, [theta, psi]: [f32; 2], turn: f32) -> bool {
        self.holds_from_centre(theta, (psi - self.centre[1]) + turn)
    }

    /// The test the two above share, with ψ's difference from the centre
    /// (in whichever turn each brings it to).
    #[inline(always)]
    fn holds_from_centre(&self, theta: f32, psi_from_centre: f32) -> bool {
        ((theta - self.centre[0]).abs() <= self.half_extent[0])
            & (psi_from_centre.abs() <= self.half_extent[1])
    }
}

/// An angle difference (degrees, within a turn and a half of zero) wrapped into
/// (−180, 180], by selects rather than branches: the differences of
/// scattered directions fall on either side at random, and a mispredicted
/// branch costs more than both arms.
#[inline(always)]
fn wrap_half_turn(x: f32) -> f32 {
    let turn = select(x > 180.0, -360.0, 0.0);
    x + select(x <= -180.0, 360.0, turn)
}

/// Stage 1: stage 2's input for the direction at elevation `e` and plane
/// `local` from the piece's centre: the nominal (θ, ψ)'s offsets from the
/// rectangle's centre, scaled to [−1, 1] on the piece (as
/// [`stage_two_input`] gives them from (θ, ψ)), which stage 2 reads as they
/// come, without a step between the two polynomials: (s, t) in the first
/// two lanes of the register the kernel returns, which stage 2's kernels
/// take as it is (as an `[f32; 2]` the compiler carried it in a general
/// register, and put it back in one for stage 2, on the chain between the
/// two polynomials).
#[inline(always)]
pub(super) fn stage_one(
    piece: &Piece,
    fit: &Fit,
    coefficients: &[Vec4],
    e: f32,
    local: f32,
) -> Vec4 {
    let (u, v) = affine(piece.centre, piece.matrix, e, local);
    (fit.nominal)(coefficients, kernel_point(u, v))
}

/// Whether stage 2's input (from [`stage_one`]) lies in the piece's
/// nominal rectangle, its margin included: the membership test.
#[inline(always)]
pub(super) fn holds(piece: &Piece, input: Vec4) -> bool {
    (input.x.abs() <= piece.input_extent[0]) & (input.y.abs() <= piece.input_extent[1])
}

/// The nominal (θ, ψ) (degrees, planes in the rectangle's turn) of stage
/// 2's input (s, t) in the first two lanes of `input`.
#[inline(always)]
pub(super) fn nominal_at(piece: &Piece, input: Vec4) -> [f32; 2] {
    let centre = piece.nominal.centre;
    [
        centre[0] + input.x * piece.half_size[0],
        centre[1] + input.y * piece.half_size[1],
    ]
}

/// A point (u, v) as the kernels take it, stage 1's or stage 2's: in the
/// first two lanes, again in the last two (as stage 1's kernel returns its
/// answer, stage 2's input).
#[inline(always)]
pub(super) fn kernel_point(u: f32, v: f32) -> Vec4 {
    Vec4::new(u, v, u, v)
}

/// Stage 2: SC and AC (not normalised), the tangent of half the twist (only
/// when asked; 0 otherwise) and SC · AC at stage 2's input (s, t) in
/// `point`'s first two lanes (from [`stage_one`], or [`stage_two_input`]'s);
/// `coefficients` start with the piece's (stage 1's first).
#[inline(always)]
pub(super) fn girdle_of(
    piece: &Piece,
    fit: &Fit,
    coefficients: &[Vec4],
    point: Vec4,
    twist: bool,
) -> ([Quat; 2], f32, Quat) {
    let b = &piece.base;
    let g = (fit.girdle)(&coefficients[fit.girdle_offset..], point);
    // The twist's polynomial straight after the girdle's, before the
    // girdle's sums and product: direction calls 1-2.5% faster than with it
    // after them (and 2% slower with it before the girdle's polynomial).
    let tan = if twist {
        b[10] + (fit.twist)(&coefficients[fit.twist_offset..], point)
    } else {
        0.0
    };
    // Four lanes at a time (written lane by lane, the compiler kept SC's
    // four sums apart).
    let quaternion = |k: usize| {
        Quat::from_vec4(Vec4::from_slice(&b[2 + k..6 + k]) + Vec4::from_slice(&g[k..k + 4]))
    };
    let (sc, ac) = (quaternion(0), quaternion(4));
    let chain = sc * ac;
    ([sc, ac], tan, chain)
}

/// Stage 2's aim of the clavicle line SC → GH (within its fit of unit
/// length, w positive) at stage 2's input (s, t) in `point`'s first two
/// lanes; `aim_coefficients`
/// are every piece's aim coefficients.
#[inline(always)]
pub(super) fn line_aim_of(aim: &AimFit, aim_coefficients: &[Vec4], point: Vec4) -> Quat {
    Quat::from_vec4((aim.kernel)(&aim_coefficients[aim.offset..], point))
}

/// Stage 2's input for nominal angles: less the piece's centre, scaled to
/// [−1, 1] on the piece (stage 2 is fitted on these values at the exact
/// angles, and stage 1 to give them).
#[inline(always)]
pub(super) fn stage_two_input(piece: &Piece, [theta, psi]: [f32; 2]) -> [f32; 2] {
    [
        (theta - piece.nominal.centre[0]) * piece.nominal_scale[0],
        (psi - piece.nominal.centre[1]) * piece.nominal_scale[1],
    ]
}

/// A direction's plane `p` from a piece's centre, wrapped into (−180, 180]:
/// what the piece's reach and its stage 1 read (computed once for both).
#[inline(always)]
pub(super) fn plane_from_centre(piece: &Piece, p: f32) -> f32 {
    wrap_half_turn(p - piece.centre[1])
}

/// Whether a piece's polynomials reach direction elevation `e` and plane
/// `local` from the piece's centre ([`plane_from_centre`]).
#[inline]
pub(super) fn reaches(piece: &Piece, e: f32, local: f32) -> bool {
    let r = piece.reach;
    (e >= r[0]) & (e <= r[1]) & (local >= r[2]) & (local <= r[3])
}

/// The affine input map of a piece, at elevation `e` and plane `local`
/// from its centre.
#[inline(always)]
pub(super) fn affine(centre: [f32; 2], m: [[f32; 2]; 2], e: f32, local: f32) -> (f32, f32) {
    let de = e - centre[0];
    (
        m[0][0] * de + m[0][1] * local,
        m[1][0] * de + m[1][1] * local,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Differences within a turn and a half of zero land in (−180, 180]:
    /// both ends of the range go to +180, whole turns come off, and a
    /// difference already in range comes back bit for bit.
    #[test]
    fn wrap_half_turn_lands_in_the_half_open_range() {
        assert_eq!(wrap_half_turn(180.0), 180.0);
        assert_eq!(wrap_half_turn(-180.0), 180.0);
        assert_eq!(wrap_half_turn(540.0), 180.0);
        assert_eq!(wrap_half_turn(270.0), -90.0);
        assert_eq!(wrap_half_turn(-270.0), 90.0);
        assert_eq!(wrap_half_turn(-360.0), 0.0);
        let mut tried = 0;
        for k in -1_000..=1_000 {
            let x = 179.999 * k as f32 / 1_000.0;
            assert_eq!(wrap_half_turn(x).to_bits(), x.to_bits(), "{x}");
            // Within the rounding of x + 360 itself (an ulp of 540).
            let shifted = wrap_half_turn(x + 360.0);
            assert!(
                (shifted - x).abs() <= 540.0 * f32::EPSILON,
                "{x}: {shifted}"
            );
            assert!(shifted > -180.0 && shifted <= 180.0, "{x}: {shifted}");
            tried += 1;
        }
        assert_eq!(tried, 2_001);
    }
}
