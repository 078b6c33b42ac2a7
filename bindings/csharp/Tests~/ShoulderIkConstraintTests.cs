// SPDX-License-Identifier: MIT OR Apache-2.0
// The Animation Rigging constraint on a stand-in humanoid (UnityEngineStandIn.cs,
// AnimationRiggingStandIn.cs), on Mono: its jobs built as the Rig Builder
// builds them (the character in its reference pose) and run on every frame
// after the Animator writes the clip's pose, beside a twin character that
// wears the LateUpdate component. Not a test inside the editor.
using System;
using ShoulderIk;
using UnityEngine;
using UnityEngine.Animations;
using UnityEngine.Animations.Rigging;
using static Checks;

static class ShoulderIkConstraintTests
{
    /// <summary>A side's constraint on its own GameObject under the character (as in a Rig), bones from the avatar.</summary>
    static ShoulderIkConstraint Constraint(Humanoid body, int side)
    {
        var holder = new GameObject(side == 0 ? "RightShoulderIK" : "LeftShoulderIK");
        holder.transform.parent = body.Root.transform;
        var constraint = holder.AddComponent<ShoulderIkConstraint>();
        constraint.Reset();
        constraint.data.side = side == 0 ? Side.Right : Side.Left;
        Check(constraint.FindHumanoidBones(), "the avatar names side " + side + "'s bones");
        return constraint;
    }

    /// <summary>One frame of the rig's stack: each job on the stream, in order.</summary>
    static void Evaluate(IAnimationJob[] jobs)
    {
        foreach (IAnimationJob job in jobs) job.ProcessAnimation(default(AnimationStream));
    }

    /// <summary>
    /// A Rig Builder first enabled mid-animation: with the mesh's bind the
    /// jobs move the bones as a twin's component enabled at the bind; with
    /// the pose held then (the option off) they do not.
    /// </summary>
    static void MeshReferencePose()
    {
        var twin = new Humanoid(true, armature: true);
        var component = twin.Root.AddComponent<ShoulderIkShoulders>();
        Call(component, "OnEnable");
        foreach (bool fromMesh in new[] { true, false })
        {
            var body = new Humanoid(true, armature: true);
            body.BindMesh("Body");
            ShoulderIkConstraint[] constraints = { Constraint(body, 0), Constraint(body, 1) };
            foreach (var constraint in constraints) constraint.data.heldPoseAsReference = !fromMesh;
            body.Pose(TestHumanoid.Direction(65, 40), 3f);
            IAnimationJob[] jobs = { constraints[0].CreateJob(body.Animator), constraints[1].CreateJob(body.Animator) };
            BindPoseSource expected = fromMesh ? BindPoseSource.SkinnedMesh : BindPoseSource.CurrentPose;
            Check(constraints[0].ReferencePoseSource == expected && constraints[1].ReferencePoseSource == expected,
                  "built mid-animation, the reference pose from " + expected);
            double worst = TestHumanoid.WorstOverClip(body, () => Evaluate(jobs), twin, () => Call(component, "LateUpdate"));
            if (fromMesh)
            {
                Check(worst < 1e-5, "built mid-animation from the mesh's bind, the bones move as the twin's (" + worst + " rad)");
                Console.WriteLine("animation rigging, mesh bind as reference pose: built mid-animation, bones within " +
                                  worst.ToString("E1") + " rad of a twin's enabled at the bind");
            }
            else
            {
                Check(worst > 1e-2, "built mid-animation from the pose held, the bones are not the twin's (" + worst + " rad)");
            }
            foreach (var job in jobs) constraints[0].DestroyJob(job);
        }
        // A constraint added by script, its data never Reset (every field its default): the mesh's bind.
        var scripted = new Humanoid(true, armature: true);
        scripted.BindMesh("Body");
        var holder = new GameObject("ScriptedShoulderIK");
        holder.transform.parent = scripted.Root.transform;
        var added = holder.AddComponent<ShoulderIkConstraint>();
        Check(added.FindHumanoidBones() && added.data.side == Side.Right, "a scripted constraint finds its bones");
        scripted.Pose(TestHumanoid.Direction(65, 40), 3f);
        IAnimationJob scriptedJob = added.CreateJob(scripted.Animator);
        Check(added.ReferencePoseSource == BindPoseSource.SkinnedMesh, "a constraint whose data was never reset takes the mesh's bind");
        added.DestroyJob(scriptedJob);
        Call(component, "OnDestroy");
    }

    /// <summary>
    /// Two shoulder constraints of one side in a row (a second round after
    /// a hand IK, docs/rigging.md): with no IK between, the second moves the
    /// bones no further but by rounding.
    /// </summary>
    static void SecondRound()
    {
        var once = new Humanoid(true);
        var twice = new Humanoid(true);
        ShoulderIkConstraint single = Constraint(once, 0), first = Constraint(twice, 0), second = Constraint(twice, 0);
        IAnimationJob[] one = { single.CreateJob(once.Animator) };
        IAnimationJob[] two = { first.CreateJob(twice.Animator), second.CreateJob(twice.Animator) };
        double worst = TestHumanoid.WorstOverClip(once, () => Evaluate(one), twice, () => Evaluate(two));
        Check(worst < 1e-6, "a second constraint of the same side after the first moves the bones no further (" + worst + " rad)");
        single.DestroyJob(one[0]);
        first.DestroyJob(two[0]);
        second.DestroyJob(two[1]);
    }

    static int Main()
    {
        // Shared solvers: one per side and interpolation.
        Check(ReferenceEquals(UnityRigs.SharedSolver(Side.Right, Interpolation.SeedSquad), UnityRigs.SharedSolver(Side.Right, Interpolation.SeedSquad))
              && !ReferenceEquals(UnityRigs.SharedSolver(Side.Right, Interpolation.SeedSquad), UnityRigs.SharedSolver(Side.Left, Interpolation.SeedSquad))
              && !ReferenceEquals(UnityRigs.SharedSolver(Side.Right, Interpolation.SeedSquad), UnityRigs.SharedSolver(Side.Right, Interpolation.Slerp)),
              "one shared solver per side and interpolation");

        // Twins: one wears the LateUpdate component, the other a rig of two constraints.
        var withComponent = new Humanoid(true);
        var component = withComponent.Root.AddComponent<ShoulderIkShoulders>();
        Call(component, "OnEnable");
        var body = new Humanoid(true);
        ShoulderIkConstraint[] constraints = { Constraint(body, 0), Constraint(body, 1) };
        foreach (var constraint in constraints) Check(constraint.IsValid(), "a constraint with its bones is valid");
        Check(constraints[0].data.chest == body.UpperChest && constraints[1].data.forearm == body.Forearm[1],
              "the chest is the clavicle's parent, the forearm the avatar's lower arm");
        Quaternion[] bindClavicle = { body.Clavicle[0].rotation, body.Clavicle[1].rotation };
        Quaternion[] bindUpperArm = { body.UpperArm[0].rotation, body.UpperArm[1].rotation };
        Debug.Warnings.Clear();
        int liveBefore = ShoulderIkConstraintJobBinder.LiveRigs;
        IAnimationJob[] jobs = { constraints[0].CreateJob(body.Animator), constraints[1].CreateJob(body.Animator) };
        Check(ShoulderIkConstraintJobBinder.LiveRigs == liveBefore + 2 && Debug.Warnings.Count == 0,
              "each job has its rig, no warning (" + string.Join("; ", Debug.Warnings) + ")");
        Check(!constraints[0].data.heldPoseAsReference && constraints[0].ReferencePoseSource == BindPoseSource.CurrentPose,
              "without a skinned mesh, the pose held at the first build");

        // The reference pose replays.
        body.Pose(TestHumanoid.Direction(90, 0), 0f);
        Evaluate(jobs);
        for (int side = 0; side < 2; side++)
        {
            Check(TestHumanoid.Rad(body.Clavicle[side].rotation, bindClavicle[side]) < 1e-4, "bind clavicle replays");
            Check(TestHumanoid.Rad(body.UpperArm[side].rotation, bindUpperArm[side]) < 1e-4, "bind upper arm replays");
        }

        // The clip: the same shoulders as the component's, the arms where the animation put them.
        var clip = TestHumanoid.Clip();
        double worstArm = 0, worstTwin = 0;
        for (int frame = 0; frame < clip.Count; frame++)
        {
            withComponent.Pose(clip[frame].Item1, clip[frame].Item2);
            Call(component, "LateUpdate");
            body.Pose(clip[frame].Item1, clip[frame].Item2);
            Quaternion[] animated = { body.UpperArm[0].rotation, body.UpperArm[1].rotation };
            Evaluate(jobs);
            for (int side = 0; side < 2; side++)
            {
                worstArm = Math.Max(worstArm, TestHumanoid.Rad(body.UpperArm[side].rotation, animated[side]));
                worstTwin = Math.Max(worstTwin, TestHumanoid.Rad(body.Clavicle[side].rotation, withComponent.Clavicle[side].rotation));
                worstTwin = Math.Max(worstTwin, TestHumanoid.Rad(body.UpperArm[side].rotation, withComponent.UpperArm[side].rotation));
            }
        }
        Check(worstArm < 1e-4, "the upper arms end where the animation put them (" + worstArm + " rad)");
        Check(worstTwin < 1e-5, "the constraint moves the bones as the component does (" + worstTwin + " rad)");
        Console.WriteLine("animation rigging: " + clip.Count + " frames, upper arms within " + worstArm.ToString("E1") +
                          " rad of the animation, bones within " + worstTwin.ToString("E1") + " rad of the component's");

        // The constraint's weight: 0 passes the animation through bit for bit, 0.5 lies halfway.
        foreach (var constraint in constraints) constraint.weight = 0f;
        body.Pose(TestHumanoid.Direction(120, 30), 1f);
        Quaternion[] before = { body.Clavicle[0].localRotation, body.UpperArm[0].localRotation, body.Clavicle[1].localRotation, body.UpperArm[1].localRotation };
        Evaluate(jobs);
        Quaternion[] after = { body.Clavicle[0].localRotation, body.UpperArm[0].localRotation, body.Clavicle[1].localRotation, body.UpperArm[1].localRotation };
        bool same = true;
        for (int k = 0; k < 4; k++) same &= Same(before[k], after[k]);
        Check(same, "weight 0 leaves the animation untouched");
        constraints[0].weight = 0.5f;
        body.Pose(TestHumanoid.Direction(150, 0), 0f);
        Quaternion animatedClavicle = body.Clavicle[0].rotation;
        Evaluate(jobs);
        Quaternion half = body.Clavicle[0].rotation;
        constraints[0].weight = 1f;
        body.Pose(TestHumanoid.Direction(150, 0), 0f);
        Evaluate(jobs);
        double toAnimation = TestHumanoid.Rad(half, animatedClavicle), toData = TestHumanoid.Rad(half, body.Clavicle[0].rotation);
        Check(Math.Abs(toAnimation - toData) < 1e-3 && toData > 1e-3, "weight 0.5 lies halfway (" + toAnimation + ", " + toData + ")");

        foreach (var job in jobs) constraints[0].DestroyJob(job);
        Check(ShoulderIkConstraintJobBinder.LiveRigs == liveBefore, "destroying the jobs frees their rigs");

        // A later build (the Rig Builder enabled again mid-animation) keeps the first build's reference pose.
        Check(constraints[0].HasReferencePose && constraints[1].HasReferencePose, "the first build kept its reference pose");
        Vector3 raisedArm = TestHumanoid.Direction(110, 50);
        body.Pose(raisedArm, 2f);
        jobs = new IAnimationJob[] { constraints[0].CreateJob(body.Animator), constraints[1].CreateJob(body.Animator) };
        Evaluate(jobs);
        Quaternion rebuilt = body.Clavicle[0].rotation;
        withComponent.Pose(raisedArm, 2f);
        Call(component, "LateUpdate");
        Check(TestHumanoid.Rad(rebuilt, withComponent.Clavicle[0].rotation) < 1e-5,
              "rebuilt in an animated pose, the constraint still moves the clavicle from the first reference pose");
        foreach (var job in jobs) constraints[0].DestroyJob(job);
        constraints[0].ForgetReferencePose();
        Check(!constraints[0].HasReferencePose, "ForgetReferencePose forgets it");
        body.Pose(raisedArm, 2f);
        jobs = new IAnimationJob[] { constraints[0].CreateJob(body.Animator), constraints[1].CreateJob(body.Animator) };
        Evaluate(jobs);
        Check(TestHumanoid.Rad(body.Clavicle[0].rotation, rebuilt) > 1e-3,
              "forgotten, the next build takes the pose it finds as the reference");
        foreach (var job in jobs) constraints[0].DestroyJob(job);
        Check(ShoulderIkConstraintJobBinder.LiveRigs == liveBefore, "every rebuilt job's rig freed");

        // Bones missing or out of order: not valid (the Rig Builder skips it).
        var other = new Humanoid(true);
        var incomplete = Constraint(other, 0);
        incomplete.data.forearm = null;
        Check(!incomplete.IsValid(), "a constraint without its forearm is not valid");
        incomplete.data.forearm = other.Forearm[0];
        incomplete.data.clavicle = other.Forearm[0];
        Check(!incomplete.IsValid(), "a constraint whose clavicle hangs below its upper arm is not valid");
        incomplete.data.clavicle = other.UpperArm[0];
        Check(!incomplete.IsValid(), "a constraint whose clavicle is its upper arm is not valid");

        // The right side's bones on a left constraint: refused with a warning; the job passes the bones through.
        var wrong = Constraint(other, 0);
        wrong.data.side = Side.Left;
        Debug.Warnings.Clear();
        IAnimationJob refused = wrong.CreateJob(other.Animator);
        Check(Debug.Warnings.Count == 1 && Debug.Warnings[0].Contains("refused") && ShoulderIkConstraintJobBinder.LiveRigs == liveBefore,
              "a refused reference pose: one warning, no rig (" + string.Join("; ", Debug.Warnings) + ")");
        other.Pose(TestHumanoid.Direction(120, 30), 1f);
        Quaternion clavicleBefore = other.Clavicle[0].localRotation, armBefore = other.UpperArm[0].localRotation;
        refused.ProcessAnimation(default(AnimationStream));
        Check(Same(clavicleBefore, other.Clavicle[0].localRotation) && Same(armBefore, other.UpperArm[0].localRotation),
              "a job without a rig passes its bones through");
        wrong.DestroyJob(refused);

        // No Humanoid Animator above: the bones stay as they were.
        var loose = new GameObject("Loose").AddComponent<ShoulderIkConstraint>();
        loose.Reset();
        Check(!loose.FindHumanoidBones() && loose.data.clavicle == null, "no Humanoid Animator: no bones found");
        Debug.Warnings.Clear();
        Call(loose, "FindHumanoidBonesFromMenu");
        Check(Debug.Warnings.Count == 1, "the context menu warns when it finds no bones");

        Call(component, "OnDestroy");
        MeshReferencePose();
        SecondRound();
        Check(ShoulderIkConstraintJobBinder.LiveRigs == liveBefore, "every job's rig freed");
        Console.WriteLine("animation rigging constraint: " + Count + " checks, " + Failures + " failed");
        return Failures == 0 ? 0 : 1;
    }
}
