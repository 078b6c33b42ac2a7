// SPDX-License-Identifier: MIT OR Apache-2.0
// The Unity component on a stand-in humanoid (UnityEngineStandIn.cs), on Mono:
// its lifecycle driven as Unity would (OnEnable, an Animator writing the clip's
// pose every frame, LateUpdate, OnDestroy). Not a test inside the editor.
using System;
using System.Reflection;
using ShoulderIk;
using UnityEngine;

static class ShoulderIkShouldersTests
{
    static int checks, failures;

    static void Check(bool ok, string what)
    {
        checks++;
        if (!ok) { failures++; Console.Error.WriteLine("FAILED: " + what); }
    }

    static void Call(object target, string method)
    {
        target.GetType().GetMethod(method, BindingFlags.Instance | BindingFlags.NonPublic).Invoke(target, null);
    }

    /// <summary>Radians between two vectors, in double (atan2 of the cross and dot products).</summary>
    static double Rad(Vector3 a, Vector3 b)
    {
        double cx = (double)a.y * b.z - (double)a.z * b.y, cy = (double)a.z * b.x - (double)a.x * b.z, cz = (double)a.x * b.y - (double)a.y * b.x;
        double dot = (double)a.x * b.x + (double)a.y * b.y + (double)a.z * b.z;
        return Math.Atan2(Math.Sqrt(cx * cx + cy * cy + cz * cz), dot);
    }

    /// <summary>Radians between two rotations, in double (each normalised first; atan2, not acos, near zero).</summary>
    static double Rad(Quaternion a, Quaternion b)
    {
        double na = Math.Sqrt((double)a.x * a.x + (double)a.y * a.y + (double)a.z * a.z + (double)a.w * a.w);
        double nb = Math.Sqrt((double)b.x * b.x + (double)b.y * b.y + (double)b.z * b.z + (double)b.w * b.w);
        double ax = a.x / na, ay = a.y / na, az = a.z / na, aw = a.w / na;
        double bx = -b.x / nb, by = -b.y / nb, bz = -b.z / nb, bw = b.w / nb; // conjugate of b
        double x = aw * bx + ax * bw + ay * bz - az * by;
        double y = aw * by - ax * bz + ay * bw + az * bx;
        double z = aw * bz + ax * by - ay * bx + az * bw;
        double w = aw * bw - ax * bx - ay * by - az * bz;
        return 2.0 * Math.Atan2(Math.Sqrt(x * x + y * y + z * z), Math.Abs(w));
    }

    /// <summary>A humanoid in T-pose, its root turned and moved in the world, every bone with its own axes.</summary>
    sealed class Humanoid
    {
        public GameObject Root;
        public Animator Animator;
        public Transform Spine, UpperChest;
        public Transform[] Clavicle = new Transform[2], UpperArm = new Transform[2], Forearm = new Transform[2];
        public Quaternion[] ClavicleBindLocal = new Quaternion[2], UpperArmBindModel = new Quaternion[2];
        public Quaternion ChestBindModel, SpineBindLocal;
        /// <summary>The thorax's turn since the bind, this frame (character space).</summary>
        public Quaternion ThoraxChange = Quaternion.identity;

        Transform Bone(string name, Transform parent, Vector3 modelPosition, Quaternion modelAxes)
        {
            var bone = new GameObject(name).transform;
            bone.parent = parent;
            bone.position = Root.transform.rotation * modelPosition + Root.transform.position;
            bone.rotation = Root.transform.rotation * modelAxes;
            return bone;
        }

        public Humanoid(bool humanoidAvatar)
        {
            Root = new GameObject("Character");
            Root.transform.position = new Vector3(3f, 0f, -2f);
            Root.transform.rotation = Quaternion.AngleAxis(30f, new Vector3(0, 1, 0));
            Animator = Root.AddComponent<Animator>();
            var hips = Bone("Hips", Root.transform, new Vector3(0, 1.0f, 0), Quaternion.AngleAxis(90f, new Vector3(1, 0, 0)));
            Spine = Bone("Spine", hips, new Vector3(0, 1.1f, 0), Quaternion.AngleAxis(-90f, new Vector3(0, 0, 1)));
            var chest = Bone("Chest", Spine, new Vector3(0, 1.25f, 0.01f), Quaternion.AngleAxis(-90f, new Vector3(0, 0, 1)));
            UpperChest = Bone("UpperChest", chest, new Vector3(0, 1.4f, 0.02f), Quaternion.AngleAxis(-85f, new Vector3(0, 0, 1)));
            ChestBindModel = Quaternion.Inverse(Root.transform.rotation) * UpperChest.rotation;
            SpineBindLocal = Spine.localRotation;
            for (int side = 0; side < 2; side++)
            {
                float x = side == 0 ? 1f : -1f; // Unity: the character's right is +x
                string name = side == 0 ? "Right" : "Left";
                Clavicle[side] = Bone(name + "Shoulder", UpperChest, new Vector3(0.03f * x, 1.48f, 0.03f),
                    Quaternion.AngleAxis(40f * x, new Vector3(0.2f, 1, 0.5f)));
                UpperArm[side] = Bone(name + "UpperArm", Clavicle[side], new Vector3(0.18f * x, 1.47f, 0.0f),
                    Quaternion.AngleAxis(-70f * x, new Vector3(1, 0.3f, 0)));
                Forearm[side] = Bone(name + "LowerArm", UpperArm[side], new Vector3(0.46f * x, 1.47f, -0.01f),
                    Quaternion.AngleAxis(15f * x, new Vector3(0, 1, 1)));
                ClavicleBindLocal[side] = Clavicle[side].localRotation;
                UpperArmBindModel[side] = Quaternion.Inverse(Root.transform.rotation) * UpperArm[side].rotation;
            }
            if (humanoidAvatar)
            {
                Animator.bones[HumanBodyBones.Chest] = chest;
                Animator.bones[HumanBodyBones.UpperChest] = UpperChest;
                Animator.bones[HumanBodyBones.RightShoulder] = Clavicle[0];
                Animator.bones[HumanBodyBones.LeftShoulder] = Clavicle[1];
                Animator.bones[HumanBodyBones.RightUpperArm] = UpperArm[0];
                Animator.bones[HumanBodyBones.LeftUpperArm] = UpperArm[1];
                Animator.bones[HumanBodyBones.RightLowerArm] = Forearm[0];
                Animator.bones[HumanBodyBones.LeftLowerArm] = Forearm[1];
            }
        }

        /// <summary>
        /// What an Animator writes for one frame: a chest sway, the clavicles
        /// at their bind, each upper arm turned from its T-pose direction to
        /// `direction` (character space, the right side's; mirrored for the left).
        /// </summary>
        public void Pose(Vector3 direction, float swayDeg)
        {
            Spine.localRotation = SpineBindLocal * Quaternion.AngleAxis(swayDeg, new Vector3(0.3f, 0.2f, 1f));
            Quaternion thoraxModel = Quaternion.Inverse(Root.transform.rotation) * UpperChest.rotation;
            Quaternion thoraxChange = thoraxModel * Quaternion.Inverse(ChestBindModel);
            ThoraxChange = thoraxChange;
            for (int side = 0; side < 2; side++)
            {
                Clavicle[side].localRotation = ClavicleBindLocal[side];
                Vector3 bind = new Vector3(side == 0 ? 1f : -1f, 0, 0);
                Vector3 wanted = side == 0 ? direction : new Vector3(-direction.x, direction.y, direction.z);
                Quaternion model = thoraxChange * Quaternion.FromToRotation(bind, wanted) * UpperArmBindModel[side];
                UpperArm[side].rotation = Root.transform.rotation * model;
            }
        }

        /// <summary>
        /// The clavicle's line (SC to shoulder) in character space, with the
        /// chest's sway since the bind taken out (the frame whose x the two
        /// sides mirror).
        /// </summary>
        public Vector3 ClavicleLine(int side)
        {
            return Quaternion.Inverse(ThoraxChange) *
                (Quaternion.Inverse(Root.transform.rotation) * (UpperArm[side].position - Clavicle[side].position));
        }
    }

    static Vector3 Direction(double elevationDeg, double planeDeg)
    {
        // Unity character space: x right, y up, z forward; plane 0 lateral, 90 forward.
        double e = elevationDeg * Math.PI / 180, p = planeDeg * Math.PI / 180;
        return new Vector3((float)(Math.Sin(e) * Math.Cos(p)), (float)-Math.Cos(e), (float)(Math.Sin(e) * Math.Sin(p)));
    }

    static void Run(bool humanoidAvatar)
    {
        string kind = humanoidAvatar ? "humanoid avatar" : "generic rig fields";
        var body = new Humanoid(humanoidAvatar);
        var shoulders = body.Root.AddComponent<ShoulderIkShoulders>();
        if (!humanoidAvatar)
        {
            shoulders.rightClavicle = body.Clavicle[0]; shoulders.rightUpperArm = body.UpperArm[0]; shoulders.rightForearm = body.Forearm[0];
            shoulders.leftClavicle = body.Clavicle[1]; shoulders.leftUpperArm = body.UpperArm[1]; shoulders.leftForearm = body.Forearm[1];
        }
        // Bind pose captured on enable, before the first animated frame.
        Quaternion[] bindClavicle = { body.Clavicle[0].rotation, body.Clavicle[1].rotation };
        Quaternion[] bindUpperArm = { body.UpperArm[0].rotation, body.UpperArm[1].rotation };
        Call(shoulders, "OnEnable");
        Check(shoulders.IsReady, kind + ": the bind pose is captured on enable");
        Check(Debug.Warnings.Count == 0, kind + ": no warning (" + string.Join("; ", Debug.Warnings) + ")");

        // The bind replays: the T-pose frame leaves the bones where they were.
        body.Pose(Direction(90, 0), 0f);
        Call(shoulders, "LateUpdate");
        for (int side = 0; side < 2; side++)
        {
            Check(Rad(body.Clavicle[side].rotation, bindClavicle[side]) < 1e-4, kind + ": bind clavicle replays");
            Check(Rad(body.UpperArm[side].rotation, bindUpperArm[side]) < 1e-4, kind + ": bind upper arm replays");
        }

        // A clip: frontal raise from arm down to overhead, a forward raise, a walk swing.
        var clip = new System.Collections.Generic.List<Tuple<Vector3, float>>();
        for (int i = 0; i <= 120; i++) clip.Add(Tuple.Create(Direction(2 + 173 * i / 120.0, 0), (float)(4 * Math.Sin(i * 0.1))));
        for (int i = 0; i <= 120; i++) clip.Add(Tuple.Create(Direction(175 - 170 * i / 120.0, 90), (float)(3 * Math.Cos(i * 0.07))));
        for (int i = 0; i <= 240; i++)
        {
            double swing = 25 * Math.Sin(i * Math.PI / 60);
            clip.Add(Tuple.Create(Direction(Math.Abs(swing) + 4, swing >= 0 ? 90 : -90), (float)(2 * Math.Sin(i * 0.05))));
        }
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
                double arm = Rad(body.UpperArm[side].rotation, animated[side]);
                worstArm = Math.Max(worstArm, arm);
                Vector3 line = body.ClavicleLine(side);
                Vector3 armDirection = Quaternion.Inverse(body.Root.transform.rotation) *
                    (body.Forearm[side].position - body.UpperArm[side].position);
                if (frame > 0 && frame != 121 && frame != 242)
                {
                    double armStep = Rad(lastArm[side], armDirection) * 180 / Math.PI;
                    double lineStep = Rad(lastLine[side], line) * 180 / Math.PI;
                    Check(lineStep <= 0.7 * armStep + 0.05, kind + ": frame " + frame + " clavicle " + lineStep + " deg for arm " + armStep);
                    if (armStep > 0.1) worstRatio = Math.Max(worstRatio, lineStep / armStep);
                }
                lastLine[side] = line;
                lastArm[side] = armDirection;
            }
            Vector3 right = body.ClavicleLine(0), left = body.ClavicleLine(1);
            worstMirror = Math.Max(worstMirror, Rad(right, new Vector3(-left.x, left.y, left.z)));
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
        body.Pose(Direction(120, 30), 1f);
        Quaternion[] before = { body.Clavicle[0].localRotation, body.UpperArm[0].localRotation, body.Clavicle[1].localRotation, body.UpperArm[1].localRotation };
        Call(shoulders, "LateUpdate");
        Quaternion[] after = { body.Clavicle[0].localRotation, body.UpperArm[0].localRotation, body.Clavicle[1].localRotation, body.UpperArm[1].localRotation };
        bool same = true;
        for (int k = 0; k < 4; k++) same &= before[k].x == after[k].x && before[k].y == after[k].y && before[k].z == after[k].z && before[k].w == after[k].w;
        Check(same, kind + ": weight 0 leaves the animation untouched");

        // Half weight: between the animation's clavicle and the data's.
        shoulders.rightWeight = 0.5f;
        body.Pose(Direction(150, 0), 0f);
        Quaternion animatedClavicle = body.Clavicle[0].rotation;
        Call(shoulders, "LateUpdate");
        Quaternion half = body.Clavicle[0].rotation;
        shoulders.rightWeight = 1f;
        body.Pose(Direction(150, 0), 0f);
        Call(shoulders, "LateUpdate");
        Quaternion full = body.Clavicle[0].rotation;
        double toAnimation = Rad(half, animatedClavicle), toData = Rad(half, full);
        Check(Math.Abs(toAnimation - toData) < 1e-3 && toData > 1e-3, kind + ": weight 0.5 lies halfway (" + toAnimation + ", " + toData + ")");

        Call(shoulders, "OnDestroy");
        Check(!shoulders.IsReady, kind + ": OnDestroy releases the rigs");
        body.Pose(Direction(60, 30), 0f);
        Quaternion animatedAfter = body.Clavicle[0].localRotation;
        Call(shoulders, "LateUpdate");
        Quaternion now = body.Clavicle[0].localRotation;
        Check(now.x == animatedAfter.x && now.y == animatedAfter.y && now.z == animatedAfter.z && now.w == animatedAfter.w,
              kind + ": nothing written once destroyed");
    }

    static int Main()
    {
        Run(true);
        Run(false);
        // A side whose bones are missing stays off with a warning.
        var bare = new GameObject("Bare");
        bare.AddComponent<Animator>();
        var component = bare.AddComponent<ShoulderIkShoulders>();
        Debug.Warnings.Clear();
        Call(component, "OnEnable");
        Check(!component.IsReady && Debug.Warnings.Count == 2, "missing bones: not ready, one warning per side");
        Call(component, "LateUpdate");
        Call(component, "OnDestroy");
        Console.WriteLine("unity component: " + checks + " checks, " + failures + " failed");
        return failures == 0 ? 0 : 1;
    }
}
