// SPDX-License-Identifier: MIT OR Apache-2.0
// The Unity component on a stand-in humanoid (UnityEngineStandIn.cs), on Mono:
// its lifecycle driven as Unity would (OnEnable, an Animator writing the clip's
// pose every frame, LateUpdate, OnDestroy). Not a test inside the editor.
using System;
using ShoulderIk;
using UnityEngine;
using static Checks;

static class ShoulderIkShouldersTests
{
    /// <summary>A generic rig's bones, given in the component's fields.</summary>
    static void GenericFields(ShoulderIkShoulders shoulders, Humanoid body)
    {
        shoulders.rightClavicle = body.Clavicle[0]; shoulders.rightUpperArm = body.UpperArm[0]; shoulders.rightForearm = body.Forearm[0];
        shoulders.leftClavicle = body.Clavicle[1]; shoulders.leftUpperArm = body.UpperArm[1]; shoulders.leftForearm = body.Forearm[1];
    }

    static void Run(bool humanoidAvatar)
    {
        string kind = humanoidAvatar ? "humanoid avatar" : "generic rig fields";
        var body = new Humanoid(humanoidAvatar);
        var shoulders = body.Root.AddComponent<ShoulderIkShoulders>();
        if (!humanoidAvatar) GenericFields(shoulders, body);
        // Bind pose captured on enable, before the first animated frame.
        Quaternion[] bindClavicle = { body.Clavicle[0].rotation, body.Clavicle[1].rotation };
        Quaternion[] bindUpperArm = { body.UpperArm[0].rotation, body.UpperArm[1].rotation };
        Call(shoulders, "OnEnable");
        Check(shoulders.IsReady, kind + ": the bind pose is captured on enable");
        Check(Debug.Warnings.Count == 0, kind + ": no warning (" + string.Join("; ", Debug.Warnings) + ")");

        // The bind replays: the T-pose frame leaves the bones where they were.
        body.Pose(TestHumanoid.Direction(90, 0), 0f);
        Call(shoulders, "LateUpdate");
        for (int side = 0; side < 2; side++)
        {
            Check(TestHumanoid.Rad(body.Clavicle[side].rotation, bindClavicle[side]) < 1e-4, kind + ": bind clavicle replays");
            Check(TestHumanoid.Rad(body.UpperArm[side].rotation, bindUpperArm[side]) < 1e-4, kind + ": bind upper arm replays");
        }

        // A clip: frontal raise from arm down to overhead, a forward raise, a walk swing.
        var clip = TestHumanoid.Clip();
        double worstArm = 0, worstMirror = 0, worstRatio = 0;
        Vector3[] lastLine = new Vector3[2], lastArm = new Vector3[2];
        float lowest = float.MaxValue, highest = float.MinValue;
        for (int frame = 0; frame < clip.Count; frame++)
        {
            body.Pose(clip[frame].Item1, clip[frame].Item2);
            Quaternion[] animated = { body.UpperArm[0].rotation, body.UpperArm[1].rotation };
            Call(shoulders, "LateUpdate");
            for (int side = 0; side < 2; side++)
            {
                double arm = TestHumanoid.Rad(body.UpperArm[side].rotation, animated[side]);
                worstArm = Math.Max(worstArm, arm);
                Vector3 line = body.ClavicleLine(side);
                Vector3 armDirection = Quaternion.Inverse(body.Root.transform.rotation) *
                    (body.Forearm[side].position - body.UpperArm[side].position);
                if (frame > 0 && frame != 121 && frame != 242)
                {
                    double armStep = TestHumanoid.Rad(lastArm[side], armDirection) * 180 / Math.PI;
                    double lineStep = TestHumanoid.Rad(lastLine[side], line) * 180 / Math.PI;
                    Check(lineStep <= 0.7 * armStep + 0.05, kind + ": frame " + frame + " clavicle " + lineStep + " deg for arm " + armStep);
                    if (armStep > 0.1) worstRatio = Math.Max(worstRatio, lineStep / armStep);
                }
                lastLine[side] = line;
                lastArm[side] = armDirection;
            }
            Vector3 right = body.ClavicleLine(0), left = body.ClavicleLine(1);
            worstMirror = Math.Max(worstMirror, TestHumanoid.Rad(right, new Vector3(-left.x, left.y, left.z)));
            if (frame <= 120)
            {
                float rise = (float)(Math.Asin(right.normalized.y) * 180 / Math.PI);
                lowest = Math.Min(lowest, rise);
                highest = Math.Max(highest, rise);
            }
        }
        Check(worstArm < 1e-4, kind + ": the upper arms end where the animation put them (" + worstArm + " rad)");
        Check(worstMirror < 1e-4, kind + ": the left clavicle mirrors the right (" + worstMirror + " rad)");
        Check(highest - lowest > 10f, kind + ": the clavicle rises with the arm (" + (highest - lowest) + " deg)");
        Console.WriteLine(kind + ": " + clip.Count + " frames, upper arms within " + worstArm.ToString("E1") +
                          " rad, left mirrors right within " + worstMirror.ToString("E1") + " rad, clavicle rises " +
                          (highest - lowest).ToString("F1") + " deg arm down to overhead, steps <= " +
                          worstRatio.ToString("F2") + " x the arm's");

        // Weight 0: the animation untouched, bit for bit.
        shoulders.rightWeight = 0f;
        shoulders.leftWeight = 0f;
        body.Pose(TestHumanoid.Direction(120, 30), 1f);
        Quaternion[] before = { body.Clavicle[0].localRotation, body.UpperArm[0].localRotation, body.Clavicle[1].localRotation, body.UpperArm[1].localRotation };
        Call(shoulders, "LateUpdate");
        Quaternion[] after = { body.Clavicle[0].localRotation, body.UpperArm[0].localRotation, body.Clavicle[1].localRotation, body.UpperArm[1].localRotation };
        bool same = true;
        for (int k = 0; k < 4; k++) same &= Same(before[k], after[k]);
        Check(same, kind + ": weight 0 leaves the animation untouched");

        // Half weight: between the animation's clavicle and the data's.
        shoulders.rightWeight = 0.5f;
        body.Pose(TestHumanoid.Direction(150, 0), 0f);
        Quaternion animatedClavicle = body.Clavicle[0].rotation;
        Call(shoulders, "LateUpdate");
        Quaternion half = body.Clavicle[0].rotation;
        shoulders.rightWeight = 1f;
        body.Pose(TestHumanoid.Direction(150, 0), 0f);
        Call(shoulders, "LateUpdate");
        Quaternion full = body.Clavicle[0].rotation;
        double toAnimation = TestHumanoid.Rad(half, animatedClavicle), toData = TestHumanoid.Rad(half, full);
        Check(Math.Abs(toAnimation - toData) < 1e-3 && toData > 1e-3, kind + ": weight 0.5 lies halfway (" + toAnimation + ", " + toData + ")");

        // A second round on the same pose (no hand IK between) changes nothing but rounding, at weight
        // 0.5 as at 1: it blends with the frame's animated clavicle, not the one the first round wrote.
        foreach (float weight in new[] { 0.5f, 1f })
        {
            shoulders.rightWeight = weight;
            body.Pose(TestHumanoid.Direction(150, 0), 0f);
            Call(shoulders, "LateUpdate");
            Quaternion first = body.Clavicle[0].rotation, firstArm = body.UpperArm[0].rotation;
            shoulders.ApplyShoulders();
            double moved = Math.Max(TestHumanoid.Rad(first, body.Clavicle[0].rotation), TestHumanoid.Rad(firstArm, body.UpperArm[0].rotation));
            Check(moved < 1e-6, kind + ": a second round on the same pose at weight " + weight + " changes nothing (" + moved + " rad)");
        }

        // A refused frame (a NaN in the animation): the animation's pose kept, one warning for a run of them.
        Debug.Warnings.Clear();
        for (int frame = 0; frame < 3; frame++)
        {
            body.Pose(TestHumanoid.Direction(100, 20), 0f);
            body.UpperArm[0].localRotation = new Quaternion(float.NaN, 0f, 0f, 1f);
            Quaternion animatedClavicleNow = body.Clavicle[0].localRotation;
            Call(shoulders, "LateUpdate");
            Check(Same(animatedClavicleNow, body.Clavicle[0].localRotation), kind + ": a refused frame keeps the animation's clavicle");
        }
        Check(Debug.Warnings.Count == 1, kind + ": three refused frames, one warning (" + Debug.Warnings.Count + ")");
        body.Pose(TestHumanoid.Direction(100, 20), 0f);
        Call(shoulders, "LateUpdate");
        body.UpperArm[0].localRotation = new Quaternion(float.NaN, 0f, 0f, 1f);
        Call(shoulders, "LateUpdate");
        Check(Debug.Warnings.Count == 2, kind + ": refused again after a good frame, one more warning");
        Debug.Warnings.Clear();

        Call(shoulders, "OnDestroy");
        Check(!shoulders.IsReady, kind + ": OnDestroy releases the rigs");
        body.Pose(TestHumanoid.Direction(60, 30), 0f);
        Quaternion animatedAfter = body.Clavicle[0].localRotation;
        Call(shoulders, "LateUpdate");
        Quaternion now = body.Clavicle[0].localRotation;
        Check(Same(now, animatedAfter), kind + ": nothing written once destroyed");
    }

    /// <summary>The worst difference (radians) between two characters, each wearing the component, over the clip.</summary>
    static double WorstOverClip(Humanoid a, ShoulderIkShoulders onA, Humanoid b, ShoulderIkShoulders onB)
    {
        return TestHumanoid.WorstOverClip(a, () => Call(onA, "LateUpdate"), b, () => Call(onB, "LateUpdate"));
    }

    /// <summary>
    /// Switched on mid-animation, the component takes its skinned mesh's
    /// bind as the bind pose: it then moves the bones as a twin enabled at
    /// the bind does, where one that takes the pose held then does not.
    /// </summary>
    static void MeshBindPose()
    {
        // The twin: enabled before the first animated frame (the pose held is the bind).
        var twin = new Humanoid(true, armature: true);
        var onTwin = twin.Root.AddComponent<ShoulderIkShoulders>();
        Call(onTwin, "OnEnable");
        Check(onTwin.BindPoseOf(Side.Right) == BindPoseSource.CurrentPose && onTwin.BindPoseOf(Side.Left) == BindPoseSource.CurrentPose,
              "without a skinned mesh, the pose held on enable");

        Vector3 playing = TestHumanoid.Direction(65, 40);
        var late = new Humanoid(true, armature: true);
        // Found first, bound to no arm: passed over.
        late.BindMesh("Hair", "RightShoulder", "LeftShoulder", "RightUpperArm", "LeftUpperArm", "RightLowerArm", "LeftLowerArm");
        late.BindMesh("Body");
        late.Pose(playing, 3f);
        var onLate = late.Root.AddComponent<ShoulderIkShoulders>();
        Debug.Warnings.Clear();
        Call(onLate, "OnEnable");
        Check(onLate.IsReady && Debug.Warnings.Count == 0, "enabled mid-animation: ready, no warning");
        Check(onLate.BindPoseOf(Side.Right) == BindPoseSource.SkinnedMesh && onLate.BindPoseOf(Side.Left) == BindPoseSource.SkinnedMesh,
              "with a skinned mesh, its bind");
        double meshWorst = WorstOverClip(late, onLate, twin, onTwin);
        Check(meshWorst < 1e-5, "enabled mid-animation with the mesh's bind, the bones move as the twin's (" + meshWorst + " rad)");

        // The pose held then instead (the option off): the arm's direction at
        // enable is taken for the bind's, and the clavicles differ.
        var naive = new Humanoid(true, armature: true);
        naive.BindMesh("Body");
        naive.Pose(playing, 3f);
        var onNaive = naive.Root.AddComponent<ShoulderIkShoulders>();
        onNaive.bindPoseFromMesh = false;
        Call(onNaive, "OnEnable");
        Check(onNaive.BindPoseOf(Side.Right) == BindPoseSource.CurrentPose, "the option off: the pose held on enable");
        double naiveWorst = WorstOverClip(naive, onNaive, twin, onTwin);
        Check(naiveWorst > 1e-2, "the pose held mid-animation is not the bind (" + naiveWorst + " rad from the twin)");

        // A mesh not bound to the right forearm: that side falls back to the pose held.
        var partial = new Humanoid(true, armature: true);
        partial.BindMesh("Body", "RightLowerArm");
        var onPartial = partial.Root.AddComponent<ShoulderIkShoulders>();
        Call(onPartial, "OnEnable");
        Check(onPartial.BindPoseOf(Side.Right) == BindPoseSource.CurrentPose && onPartial.BindPoseOf(Side.Left) == BindPoseSource.SkinnedMesh,
              "a bone no mesh is bound to: that side takes the pose held");
        double partialWorst = WorstOverClip(partial, onPartial, twin, onTwin);
        Check(partialWorst < 1e-5, "enabled at the bind, both sources agree (" + partialWorst + " rad)");

        // CaptureBindPose takes the pose held, mesh or not.
        Check(onPartial.CaptureBindPose() && onPartial.BindPoseOf(Side.Left) == BindPoseSource.CurrentPose,
              "CaptureBindPose takes the pose held");
        Console.WriteLine("mesh bind pose: enabled mid-animation, bones within " + meshWorst.ToString("E1") +
                          " rad of a twin enabled at the bind (the pose held instead: " + naiveWorst.ToString("F3") + " rad)");
        foreach (var component in new[] { onTwin, onLate, onNaive, onPartial }) Call(component, "OnDestroy");
    }

    /// <summary>
    /// The options changed while playing: a side switched on later moves, and
    /// another interpolation takes effect at once, from the bind pose taken
    /// at enable (not the pose held when changed).
    /// </summary>
    static void LiveOptions()
    {
        var body = new Humanoid(true);
        var shoulders = body.Root.AddComponent<ShoulderIkShoulders>();
        shoulders.rightSide = false;
        Call(shoulders, "OnEnable");
        var slerpTwin = new Humanoid(true);
        var onSlerpTwin = slerpTwin.Root.AddComponent<ShoulderIkShoulders>();
        onSlerpTwin.interpolation = Interpolation.Slerp;
        Call(onSlerpTwin, "OnEnable");

        body.Pose(TestHumanoid.Direction(120, 30), 2f);
        Quaternion animated = body.Clavicle[0].rotation;
        Call(shoulders, "LateUpdate");
        Check(Same(body.Clavicle[0].rotation, animated), "a side switched off is left as animated");
        shoulders.rightSide = true;
        body.Pose(TestHumanoid.Direction(120, 30), 2f);
        Call(shoulders, "LateUpdate");
        Check(TestHumanoid.Rad(body.Clavicle[0].rotation, animated) > 1e-2, "a side switched on while playing moves");
        double seedAgainstSlerp = TestHumanoid.WorstOverClip(body, () => Call(shoulders, "LateUpdate"),
                                                            slerpTwin, () => Call(onSlerpTwin, "LateUpdate"));
        Check(seedAgainstSlerp > 1e-3, "seed squad is not slerp (" + seedAgainstSlerp + " rad)");
        shoulders.interpolation = Interpolation.Slerp;
        double switched = TestHumanoid.WorstOverClip(body, () => Call(shoulders, "LateUpdate"),
                                                     slerpTwin, () => Call(onSlerpTwin, "LateUpdate"));
        Check(switched < 1e-7, "slerp chosen while playing: the bones as a twin's built with it at the bind (" + switched + " rad)");
        Console.WriteLine("live options: a side switched on while playing moves; slerp chosen while playing gives a slerp twin's bones within " +
                          switched.ToString("E1") + " rad (seed squad: " + seedAgainstSlerp.ToString("F4") + " rad from them)");
        Call(shoulders, "OnDestroy");
        Call(onSlerpTwin, "OnDestroy");
    }

    /// <summary>
    /// A clip that does not key the clavicles (the Animator leaves them as
    /// the component wrote them): at weight 0.5 the blend is still with the
    /// animation's clavicle, as on a twin whose clip keys them at the bind.
    /// </summary>
    static void UnkeyedClavicles()
    {
        var unkeyed = new Humanoid(false);
        var keyed = new Humanoid(false);
        var shoulders = new ShoulderIkShoulders[2];
        Humanoid[] bodies = { unkeyed, keyed };
        for (int k = 0; k < 2; k++)
        {
            shoulders[k] = bodies[k].Root.AddComponent<ShoulderIkShoulders>();
            GenericFields(shoulders[k], bodies[k]);
            shoulders[k].rightWeight = shoulders[k].leftWeight = 0.5f;
            Call(shoulders[k], "OnEnable");
        }
        double worst = 0;
        foreach (var frame in TestHumanoid.Clip())
        {
            unkeyed.Pose(frame.Item1, frame.Item2, clavicles: false);
            keyed.Pose(frame.Item1, frame.Item2);
            Call(shoulders[0], "LateUpdate");
            Call(shoulders[1], "LateUpdate");
            for (int side = 0; side < 2; side++)
                worst = Math.Max(worst, TestHumanoid.Rad(unkeyed.Clavicle[side].rotation, keyed.Clavicle[side].rotation));
        }
        Check(worst < 1e-5, "clavicles the clip does not key: weight 0.5 blends with the animation's, as when keyed (" + worst + " rad)");
        Console.WriteLine("unkeyed clavicles at weight 0.5: within " + worst.ToString("E1") + " rad of a twin whose clip keys them");
        foreach (var component in shoulders) Call(component, "OnDestroy");
    }

    /// <summary>
    /// An avatar without its optional "shoulder" bones: the upper arm's
    /// parent is the clavicle, and the component moves it as a twin's whose
    /// avatar maps it; an arm hung straight on the chest has none.
    /// </summary>
    static void UnmappedShoulders()
    {
        var mapped = new Humanoid(true);
        var unmapped = new Humanoid(true);
        unmapped.Animator.bones.Remove(HumanBodyBones.RightShoulder);
        unmapped.Animator.bones.Remove(HumanBodyBones.LeftShoulder);
        var onMapped = mapped.Root.AddComponent<ShoulderIkShoulders>();
        var onUnmapped = unmapped.Root.AddComponent<ShoulderIkShoulders>();
        Debug.Warnings.Clear();
        Call(onMapped, "OnEnable");
        Call(onUnmapped, "OnEnable");
        Check(onUnmapped.IsReady && Debug.Warnings.Count == 0, "no shoulder bones in the avatar: ready, no warning");
        double worst = TestHumanoid.WorstOverClip(unmapped, () => Call(onUnmapped, "LateUpdate"), mapped, () => Call(onMapped, "LateUpdate"));
        Check(worst < 1e-6, "the upper arm's parent moves as a mapped clavicle does (" + worst + " rad)");

        Transform clavicle, upperArm, forearm;
        var chestHung = new Humanoid(true);
        chestHung.Animator.bones.Remove(HumanBodyBones.RightShoulder);
        chestHung.UpperArm[0].parent = chestHung.UpperChest;
        UnityRigs.HumanoidArm(chestHung.Animator, Side.Right, out clavicle, out upperArm, out forearm);
        Check(clavicle == null && upperArm == chestHung.UpperArm[0], "an upper arm hung on the chest: no clavicle");
        foreach (var component in new[] { onMapped, onUnmapped }) Call(component, "OnDestroy");
    }

    static int Main()
    {
        Run(true);
        Run(false);
        MeshBindPose();
        LiveOptions();
        UnkeyedClavicles();
        UnmappedShoulders();
        // A side whose bones are missing stays off with a warning.
        var bare = new GameObject("Bare");
        bare.AddComponent<Animator>();
        var component = bare.AddComponent<ShoulderIkShoulders>();
        Debug.Warnings.Clear();
        Call(component, "OnEnable");
        Check(!component.IsReady && Debug.Warnings.Count == 2, "missing bones: not ready, one warning per side");
        Call(component, "LateUpdate");
        Call(component, "OnDestroy");
        Console.WriteLine("unity component: " + Count + " checks, " + Failures + " failed");
        return Failures == 0 ? 0 : 1;
    }
}
