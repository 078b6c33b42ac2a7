//! Arm mode's calls: a pose from the humerus or its direction alone, one or
//! many, in f32 on the baked map or in f64, the girdle rig mode reads, and
//! the left side's mirror around them.

use super::checks::{
    at_working_scale, at_working_scale_squared, check_lengths, in_batch, normalisable_f32,
    swing_direction_f32, unit,
};
use super::{ArmPosture, OutOfRange, ShoulderPose, ShoulderPoseF64, Side, Solver};
use crate::arm::{
    scaled_hanging_axis, swing_from_hanging, swing_from_hanging_f32, swing_then_twist_f32,
    swings_from_hanging_f32_four, ArmSolution, Baked, BakedAim, HUMERUS_AXIS,
};
use crate::error::Error;
use crate::rotation::{mirror_sagittal, mirror_sagittal_f64};
use glam::{DQuat, DVec3, Quat, Vec3, Vec4};

impl Solver {
    /// Arm mode: the pose whose chain SC·AC·GH is exactly `humerus_in_thorax`
    /// (the humerus frame in the thorax frame), with the girdle (SC, AC) that
    /// the data gives for the direction of that humerus. Non-unit quaternions
    /// are normalised; zero, NaN or infinite ones are an error.
    pub fn evaluate_arm(&self, humerus_in_thorax: Quat) -> Result<ShoulderPose, Error> {
        self.evaluate_arm_inline(humerus_in_thorax)
    }

    /// [`Solver::evaluate_arm`], always inlined: what the C boundary's
    /// export calls, where a call and the copy of its result out of it cost
    /// every single call about 10 ns (the batches' rare fallbacks call the
    /// outlined one, which keeps their loops small).
    #[inline(always)]
    pub(crate) fn evaluate_arm_inline(
        &self,
        humerus_in_thorax: Quat,
    ) -> Result<ShoulderPose, Error> {
        // The fast path in f32 (the baked girdle is f32 already); inputs f32
        // cannot normalise, and directions without a fit, take the f64 path,
        // which also gives the errors.
        // The direction's angles do not depend on the humerus's scale, and
        // GH is normalised at the end.
        let fast = at_working_scale(humerus_in_thorax).and_then(|humerus| {
            let humerus = self.to_right_f32(humerus);
            Some((humerus, self.arm.fast(scaled_hanging_axis(humerus), false)?))
        });
        let Some((humerus, baked)) = fast else {
            return self
                .evaluate_arm_f64(humerus_in_thorax.as_dquat())
                .map(ShoulderPose::from);
        };
        self.pose_from_baked(&baked, humerus)
    }

    /// [`Solver::evaluate_arm`] in f64. The chain closes on the input in f64
    /// arithmetic (GH = (SC·AC)⁻¹·H); the girdle is the fast path's (f32
    /// polynomial values: within the fit tolerance of the exact inversion,
    /// 4.5e-7 rad measured on the shipped table).
    pub fn evaluate_arm_f64(&self, humerus_in_thorax: DQuat) -> Result<ShoulderPoseF64, Error> {
        let components = humerus_in_thorax.to_array();
        let humerus = DQuat::from_array(unit(&components, "humerus_in_thorax")?);
        let humerus = self.to_right(humerus);
        let solution = self.solve_right(humerus * HUMERUS_AXIS, false)?;
        Ok(self.for_side(pose_from(solution.girdle, humerus)))
    }

    /// Arm mode for many humerus orientations: `out[i]` is
    /// [`Solver::evaluate_arm`] of `humerus_in_thorax[i]`.
    ///
    /// All or nothing, like [`Solver::evaluate_batch`]: every input is checked
    /// first (NaN, infinite, zero); a rejecting solver also solves every
    /// element once before writing any, which doubles the cost of the call.
    pub fn evaluate_arm_batch(
        &self,
        humerus_in_thorax: &[Quat],
        out: &mut [ShoulderPose],
    ) -> Result<(), Error> {
        check_lengths(&[humerus_in_thorax.len()], out.len())?;
        self.evaluate_arm_batch_with(
            humerus_in_thorax.len(),
            |index| humerus_in_thorax[index],
            |index, pose| out[index] = pose,
        )
    }

    /// [`Solver::evaluate_arm_batch`] over `count` inputs given by
    /// `humerus(index)`, handing each result to `write(index, pose)` in order,
    /// only after every input passed [`Solver::check_arm`].
    pub fn evaluate_arm_batch_with(
        &self,
        count: usize,
        humerus: impl Fn(usize) -> Quat,
        mut write: impl FnMut(usize, ShoulderPose),
    ) -> Result<(), Error> {
        for index in 0..count {
            self.check_arm(humerus(index)).map_err(in_batch(index))?;
        }
        // Four at a time: their direction angles side by side.
        let mut index = 0;
        while index + 4 <= count {
            let humeri = std::array::from_fn(|k| humerus(index + k));
            self.evaluate_arm_four(humeri, |k, pose| write(index + k, pose))?;
            index += 4;
        }
        for index in index..count {
            write(index, self.evaluate_arm(humerus(index))?);
        }
        Ok(())
    }

    /// [`Solver::evaluate_arm`] of four humeri, identical to four calls,
    /// handing each pose to `write(k, pose)` in order: the fast path of all
    /// four located at once ([`ArmModel::locate_four`](crate::arm::ArmModel::locate_four)), the single call for any that
    /// it does not answer.
    #[inline]
    fn evaluate_arm_four(
        &self,
        humeri: [Quat; 4],
        mut write: impl FnMut(usize, ShoulderPose),
    ) -> Result<(), Error> {
        let scaled = humeri.map(at_working_scale);
        // Nearly always all four in f32's range (one test and no branch per
        // lane: measured 7% faster than choosing lane by lane).
        if !scaled.iter().all(Option::is_some) {
            for (k, &humerus) in humeri.iter().enumerate() {
                write(k, self.evaluate_arm(humerus)?);
            }
            return Ok(());
        }
        let right = scaled.map(|humerus| self.to_right_f32(humerus.unwrap_or(Quat::IDENTITY)));
        // Located four at a time, then each lane answered and written in
        // turn (not all four answers first: that kept four of them in memory
        // between two loops).
        let located = self.arm.locate_four(right.map(scaled_hanging_axis));
        for k in 0..4 {
            let pose = match self.arm.fast_located(located[k], false) {
                Some(baked) => self.pose_from_baked(&baked, right[k])?,
                None => self.evaluate_arm(humeri[k])?,
            };
            write(k, pose);
        }
        Ok(())
    }

    /// Whether [`Solver::evaluate_arm`] would succeed for this input.
    pub fn check_arm(&self, humerus_in_thorax: Quat) -> Result<(), Error> {
        // A squared length f32 can normalise by belongs to a finite, non-zero
        // quaternion (nearly every input, without a test per component);
        // otherwise the f64 check, which names the fault.
        if !normalisable_f32(humerus_in_thorax.length_squared()) {
            unit(
                &humerus_in_thorax.as_dquat().to_array(),
                "humerus_in_thorax",
            )?;
        }
        if self.options.out_of_range == OutOfRange::Reject {
            self.evaluate_arm(humerus_in_thorax)?;
        }
        Ok(())
    }

    /// Arm mode from the direction of the humerus alone (GH to elbow, thorax
    /// axes): the humerus ends up exactly along it, with the axial rotation
    /// and the girdle from the data. Non-unit vectors are normalised; zero,
    /// NaN or infinite ones are an error.
    pub fn evaluate_direction(&self, humerus_axis_in_thorax: Vec3) -> Result<ShoulderPose, Error> {
        self.evaluate_direction_inline(humerus_axis_in_thorax)
    }

    /// [`Solver::evaluate_direction`], always inlined: what the C boundary's
    /// export calls (see [`Solver::evaluate_arm_inline`]).
    #[inline(always)]
    pub(crate) fn evaluate_direction_inline(
        &self,
        humerus_axis_in_thorax: Vec3,
    ) -> Result<ShoulderPose, Error> {
        // The baked map reads the direction as the swing takes it (its
        // angles do not depend on the scale), and the swing takes its length,
        // so that the length's square root runs beside the map rather than
        // before it, on the chain every evaluation starts with.
        let fast = swing_direction_f32(humerus_axis_in_thorax).and_then(|(direction, length)| {
            let direction = self.to_right_direction_f32(direction.to_array());
            Some((direction, length, self.arm.fast(direction, true)?))
        });
        let Some((direction, length, baked)) = fast else {
            return self
                .evaluate_direction_f64(humerus_axis_in_thorax.as_dvec3())
                .map(ShoulderPose::from);
        };
        self.pose_from_swing(&baked, swing_from_hanging_f32(direction, length))
    }

    /// The fast path's pose for a right-side direction from its baked
    /// answer (the twist asked for) and its swing from hanging
    /// ([`swing_from_hanging_f32`] of the direction as
    /// [`swing_direction_f32`] gives it): the swing, then the twist.
    #[inline(always)]
    fn pose_from_swing(&self, baked: &Baked, swing: Quat) -> Result<ShoulderPose, Error> {
        // Neither the swing nor the twist is unit: GH's normalisation at the
        // end takes their scale out.
        let humerus = swing_then_twist_f32(swing, baked.twist_tan);
        self.pose_from_baked(baked, humerus)
    }

    /// A direction's components on the right side (z mirrored for a left
    /// solver), in f32.
    #[inline(always)]
    fn to_right_direction_f32(&self, [x, y, z]: [f32; 3]) -> Vec3 {
        match self.options.side {
            Side::Right => Vec3::new(x, y, z),
            Side::Left => Vec3::new(x, y, -z),
        }
    }

    /// Arm mode for many humerus directions: `out[i]` is
    /// [`Solver::evaluate_direction`] of `humerus_axis_in_thorax[i]`, bit for
    /// bit.
    ///
    /// All or nothing, like [`Solver::evaluate_arm_batch`]: every input is
    /// checked first ([`Solver::check_direction`]: NaN, infinite, zero); a
    /// rejecting solver also solves every element once before writing any.
    pub fn evaluate_direction_batch(
        &self,
        humerus_axis_in_thorax: &[Vec3],
        out: &mut [ShoulderPose],
    ) -> Result<(), Error> {
        check_lengths(&[humerus_axis_in_thorax.len()], out.len())?;
        self.evaluate_direction_batch_with(
            humerus_axis_in_thorax.len(),
            |index| humerus_axis_in_thorax[index],
            |index, pose| out[index] = pose,
        )
    }

    /// [`Solver::evaluate_direction_batch`] over `count` inputs given by
    /// `direction(index)`, handing each result to `write(index, pose)` in
    /// order, only after every input passed [`Solver::check_direction`].
    pub fn evaluate_direction_batch_with(
        &self,
        count: usize,
        direction: impl Fn(usize) -> Vec3,
        mut write: impl FnMut(usize, ShoulderPose),
    ) -> Result<(), Error> {
        for index in 0..count {
            self.check_direction(direction(index))
                .map_err(in_batch(index))?;
        }
        // Four at a time: their angles side by side, as for humeri.
        let mut index = 0;
        while index + 4 <= count {
            let directions = std::array::from_fn(|k| direction(index + k));
            self.evaluate_direction_four(directions, |k, pose| write(index + k, pose))?;
            index += 4;
        }
        for index in index..count {
            write(index, self.evaluate_direction_outlined(direction(index))?);
        }
        Ok(())
    }

    /// [`Solver::evaluate_direction`] of four directions, identical to four
    /// calls: located at once, each lane then answered as the single call
    /// answers it.
    #[inline]
    fn evaluate_direction_four(
        &self,
        directions: [Vec3; 4],
        mut write: impl FnMut(usize, ShoulderPose),
    ) -> Result<(), Error> {
        // Nearly always all four at the working scale, where the single
        // call takes each as it is ([`swing_direction_f32`]).
        let lengths_squared = directions.map(Vec3::length_squared);
        if !lengths_squared
            .iter()
            .all(|&length_squared| at_working_scale_squared(length_squared))
        {
            for (k, &direction) in directions.iter().enumerate() {
                write(k, self.evaluate_direction_outlined(direction)?);
            }
            return Ok(());
        }
        let given = directions.map(|direction| self.to_right_direction_f32(direction.to_array()));
        // The four swings side by side (lane by lane the single calls').
        let component = |axis: usize| Vec4::from_array(given.map(|direction| direction[axis]));
        let lengths = Vec4::from_array(lengths_squared).sqrt();
        let swings =
            swings_from_hanging_f32_four([component(0), component(1), component(2)], lengths);
        let located = self.arm.locate_four(given);
        for k in 0..4 {
            let pose = match self.arm.fast_located(located[k], true) {
                Some(baked) => self.pose_from_swing(&baked, swings[k])?,
                None => self.evaluate_direction_outlined(directions[k])?,
            };
            write(k, pose);
        }
        Ok(())
    }

    /// [`Solver::evaluate_direction`] for the batch's checks, its rare
    /// fallbacks and its last few elements: a function of its own, so that
    /// the public one keeps no caller inside the library and a caller's
    /// build with link-time optimisation can inline it into its loop (with
    /// these three calling it, it stayed a call, and criterion's loop over it
    /// took 110 ns where it had taken 88).
    #[inline(never)]
    fn evaluate_direction_outlined(
        &self,
        humerus_axis_in_thorax: Vec3,
    ) -> Result<ShoulderPose, Error> {
        self.evaluate_direction_inline(humerus_axis_in_thorax)
    }

    /// Whether [`Solver::evaluate_direction`] would succeed for this input.
    pub fn check_direction(&self, humerus_axis_in_thorax: Vec3) -> Result<(), Error> {
        // Every direction f32 can normalise is finite and not zero;
        // otherwise the f64 check, which names the fault.
        if !normalisable_f32(humerus_axis_in_thorax.length_squared()) {
            unit(
                &humerus_axis_in_thorax.as_dvec3().to_array(),
                "humerus_axis_in_thorax",
            )?;
        }
        if self.options.out_of_range == OutOfRange::Reject {
            self.evaluate_direction_outlined(humerus_axis_in_thorax)?;
        }
        Ok(())
    }

    /// [`Solver::evaluate_direction`] in f64, with the girdle's precision as
    /// in [`Solver::evaluate_arm_f64`].
    pub fn evaluate_direction_f64(
        &self,
        humerus_axis_in_thorax: DVec3,
    ) -> Result<ShoulderPoseF64, Error> {
        let direction = self.right_side_direction(humerus_axis_in_thorax)?;
        let solution = self.solve_right(direction, true)?;
        let twist = solution.twist_rad.unwrap_or(0.0);
        let humerus = swing_from_hanging(direction) * DQuat::from_rotation_y(twist);
        Ok(self.for_side(pose_from(solution.girdle, humerus)))
    }

    /// Where arm mode places a humerus direction (thorax axes, this solver's
    /// side) on the data: the nominal elevation and plane whose extended data
    /// chain points along it, and whether that lies in the table.
    pub fn arm_posture(&self, humerus_axis_in_thorax: DVec3) -> Result<ArmPosture, Error> {
        let direction = self.right_side_direction(humerus_axis_in_thorax)?;
        Ok(self.arm.posture(&self.paper, direction))
    }

    /// SC and AC with the arm hanging (elevation 0), right side: the rest
    /// pose that arm mode's extension reaches below the table.
    pub fn rest_girdle(&self) -> [DQuat; 2] {
        self.arm.rest_girdle()
    }

    /// SC and AC with the arm straight up (elevation 180), right side.
    pub fn overhead_girdle(&self) -> [DQuat; 2] {
        self.arm.overhead_girdle()
    }

    /// Arm mode's reference: the inversion done exactly (the exact f64
    /// surface of [`Solver::evaluate_f64`] and its extension, Newton's
    /// method to 1e-10°), with the twist, for a humerus direction of this
    /// solver's side. Slow (tens of microseconds): it is what the fast path
    /// of [`Solver::evaluate_direction`] is built from and checked against.
    pub fn evaluate_direction_exact(
        &self,
        humerus_axis_in_thorax: DVec3,
    ) -> Result<ShoulderPoseF64, Error> {
        let direction = self.right_side_direction(humerus_axis_in_thorax)?;
        let solution = self.exact_inversion(direction)?;
        let twist = solution.twist_rad.unwrap_or(0.0);
        let humerus = swing_from_hanging(direction) * DQuat::from_rotation_y(twist);
        Ok(self.for_side(pose_from(solution.girdle, humerus)))
    }

    /// [`Solver::evaluate_arm`] by the exact inversion of
    /// [`Solver::evaluate_direction_exact`].
    pub fn evaluate_arm_exact(&self, humerus_in_thorax: DQuat) -> Result<ShoulderPoseF64, Error> {
        let components = humerus_in_thorax.to_array();
        let humerus = DQuat::from_array(unit(&components, "humerus_in_thorax")?);
        let humerus = self.to_right(humerus);
        let solution = self.exact_inversion(humerus * HUMERUS_AXIS)?;
        Ok(self.for_side(pose_from(solution.girdle, humerus)))
    }

    /// The reference inversion on the exact surface, with the range policy.
    fn exact_inversion(&self, direction: DVec3) -> Result<ArmSolution, Error> {
        let solution = self.arm.solve_exactly(&self.paper, direction);
        self.reject_outside(&solution)?;
        Ok(solution)
    }

    /// Arm mode's girdle (SC, AC of the right side) for a unit direction of
    /// the right humerus, with this solver's range policy: what rig mode
    /// builds on.
    pub(crate) fn girdle_right(&self, direction: DVec3) -> Result<[DQuat; 2], Error> {
        Ok(self.solve_right(direction, false)?.girdle)
    }

    /// [`Solver::girdle_right`] in f32 from the baked map alone (SC and AC
    /// not normalised, and their product: see [`Baked`]), with the range
    /// policy; `Ok(None)` where the baked map has no fit (the f64 path
    /// answers). `direction` may have any positive scale.
    #[inline]
    pub(crate) fn girdle_right_fast(&self, direction: Vec3) -> Result<Option<Baked>, Error> {
        let Some(baked) = self.arm.fast(direction, false) else {
            return Ok(None);
        };
        self.reject_outside_f32(&baked)?;
        Ok(Some(baked))
    }

    /// This solver with the aim polynomials of the pieces `keep` refuses
    /// dropped, as where their fits miss the tolerance (tables other than
    /// the shipped one): for tests of rig mode's path from the girdle.
    #[cfg(test)]
    pub(crate) fn without_aim_fits(&self, keep: impl Fn(usize) -> bool) -> Solver {
        let mut solver = self.clone();
        solver.arm.drop_aim_fits(keep);
        solver
    }

    /// The aim of the data's clavicle line SC → GH for a direction of the
    /// right humerus (any positive scale), from the baked map's polynomial,
    /// with the range policy: what rig mode without a scapula bone builds
    /// on. `Ok(None)` where the baked map has no such polynomial (the
    /// girdle's path answers).
    #[inline]
    pub(crate) fn line_aim_right_fast(&self, direction: Vec3) -> Result<Option<BakedAim>, Error> {
        let Some(aim) = self.arm.fast_line_aim(direction) else {
            return Ok(None);
        };
        self.reject_outside_nominal(aim.inside_table, aim.nominal_deg)?;
        Ok(Some(aim))
    }

    /// [`Solver::line_aim_right_fast`] of four directions, identical to
    /// four calls (the first error, if any, in lane order), located four at
    /// a time.
    #[inline]
    pub(crate) fn line_aim_right_fast_four(
        &self,
        directions: [Vec3; 4],
    ) -> Result<[Option<BakedAim>; 4], Error> {
        let aims = self
            .arm
            .locate_four(directions)
            .map(|located| self.arm.fast_line_aim_located(located));
        for aim in aims.iter().flatten() {
            self.reject_outside_nominal(aim.inside_table, aim.nominal_deg)?;
        }
        Ok(aims)
    }

    /// [`Solver::girdle_right_fast`] of four directions, identical to four
    /// calls (the first error, if any, in lane order).
    #[inline]
    pub(crate) fn girdle_right_fast_four(
        &self,
        directions: [Vec3; 4],
    ) -> Result<[Option<Baked>; 4], Error> {
        let baked = self.arm.fast_four(directions, false);
        for lane in baked.iter().flatten() {
            self.reject_outside_f32(lane)?;
        }
        Ok(baked)
    }

    /// [`Solver::girdle_right`] by the reference inversion (no fast path).
    pub(crate) fn girdle_right_exact(&self, direction: DVec3) -> Result<[DQuat; 2], Error> {
        Ok(self.exact_inversion(direction)?.girdle)
    }

    /// Arm mode's inversion for a right-side direction, with the twist if asked.
    fn solve_right(&self, direction: DVec3, twist: bool) -> Result<ArmSolution, Error> {
        let solution = self.arm.solve(&self.paper, direction, twist);
        self.reject_outside(&solution)?;
        Ok(solution)
    }

    /// The fast path's pose from the baked girdle and the right humerus
    /// (any positive scale): a rejecting solver's error outside the table, else GH closing
    /// the chain (GH = (SC·AC)⁻¹·H) and the pose on this solver's side.
    #[inline]
    fn pose_from_baked(&self, baked: &Baked, humerus: Quat) -> Result<ShoulderPose, Error> {
        self.reject_outside_f32(baked)?;
        // GH's length is known before its product, |SC|·|AC|·|H| (the
        // chain is SC·AC of the same values): its square root runs beside
        // the product rather than after it. Unit within a few f32 ulps
        // (measured over 10^6 random inputs: 3.6e-7 for arm calls and
        // 3.0e-7 for direction calls, where normalising after the product
        // gave 1.2e-7 and 1.8e-7).
        // Arm batches through the C ABI 2-4% faster (glm_peer, runs
        // alternating); single calls within their noise.
        // The three lengths in the lanes of one square root and one
        // division (SC and AC scaled by their reciprocal lengths, within an
        // ulp of glam's division by the length: unit within 1.7e-7 over
        // 10^6 random humeri, from 1.6e-7): two of each fewer per call;
        // through the C ABI on the Zen 5 machine arm singles 1-1.5% faster,
        // direction batches 5-9% (hanging arms unchanged), every other row
        // within 1% (glm_peer, six runs alternating).
        let [sc_squared, ac_squared] = baked.girdle.map(Quat::length_squared);
        let gh_squared = sc_squared * ac_squared * humerus.length_squared();
        let inverse_lengths = Vec4::ONE / Vec4::new(sc_squared, ac_squared, gh_squared, 1.0).sqrt();
        let sc = baked.girdle[0] * inverse_lengths.x;
        let ac = baked.girdle[1] * inverse_lengths.y;
        let gh_scale = inverse_lengths.z;
        let gh = (baked.chain.conjugate() * humerus) * gh_scale;
        Ok(self.for_side_f32(ShoulderPose { sc, ac, gh }))
    }

    /// [`Solver::reject_outside`] for the f32 fast path's answer.
    #[inline]
    fn reject_outside_f32(&self, baked: &Baked) -> Result<(), Error> {
        self.reject_outside_nominal(baked.inside_table, baked.nominal_deg)
    }

    /// [`Solver::reject_outside_f32`] for an answer at nominal (elevation,
    /// plane) (degrees) and whether it lies in the table.
    #[inline(always)]
    fn reject_outside_nominal(
        &self,
        inside_table: bool,
        nominal_deg: [f32; 2],
    ) -> Result<(), Error> {
        if self.options.out_of_range == OutOfRange::Reject && !inside_table {
            return Err(Error::OutsideData {
                elevation_deg: f64::from(nominal_deg[0]),
                plane_deg: f64::from(nominal_deg[1]),
            });
        }
        Ok(())
    }

    /// The error of a rejecting solver for an answer outside the table.
    fn reject_outside(&self, solution: &ArmSolution) -> Result<(), Error> {
        if self.options.out_of_range == OutOfRange::Reject && !solution.inside_table {
            return Err(Error::OutsideData {
                elevation_deg: solution.elevation_deg,
                plane_deg: solution.plane_deg,
            });
        }
        Ok(())
    }

    /// A humerus direction of this solver's side, normalised, as the right
    /// side's (mirrored across the sagittal plane for a left solver).
    fn right_side_direction(&self, humerus_axis_in_thorax: DVec3) -> Result<DVec3, Error> {
        let direction = DVec3::from_array(unit(
            &humerus_axis_in_thorax.to_array(),
            "humerus_axis_in_thorax",
        )?);
        Ok(match self.options.side {
            Side::Right => direction,
            Side::Left => DVec3::new(direction.x, direction.y, -direction.z),
        })
    }

    fn to_right(&self, q: DQuat) -> DQuat {
        match self.options.side {
            Side::Right => q,
            Side::Left => mirror_sagittal_f64(q),
        }
    }

    #[inline]
    fn to_right_f32(&self, q: Quat) -> Quat {
        match self.options.side {
            Side::Right => q,
            Side::Left => mirror_sagittal(q),
        }
    }

    #[inline]
    fn for_side_f32(&self, pose: ShoulderPose) -> ShoulderPose {
        match self.options.side {
            Side::Right => pose,
            Side::Left => ShoulderPose {
                sc: mirror_sagittal(pose.sc),
                ac: mirror_sagittal(pose.ac),
                gh: mirror_sagittal(pose.gh),
            },
        }
    }

    pub(super) fn for_side(&self, pose: ShoulderPoseF64) -> ShoulderPoseF64 {
        match self.options.side {
            Side::Right => pose,
            Side::Left => ShoulderPoseF64 {
                sc: mirror_sagittal_f64(pose.sc),
                ac: mirror_sagittal_f64(pose.ac),
                gh: mirror_sagittal_f64(pose.gh),
            },
        }
    }
}

/// The pose with the given girdle whose chain is exactly `humerus`: GH = (SC·AC)⁻¹·H.
fn pose_from([sc, ac]: [DQuat; 2], humerus: DQuat) -> ShoulderPoseF64 {
    let gh = ((sc * ac).conjugate() * humerus).normalize();
    ShoulderPoseF64 { sc, ac, gh }
}
