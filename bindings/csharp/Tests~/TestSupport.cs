// SPDX-License-Identifier: MIT OR Apache-2.0
// What the Unity component's and the Animation Rigging constraint's tests
// share (on Mono, UnityEngineStandIn.cs): their checks, the stand-in humanoid,
// its clip and the measures.
using System;
using System.Collections.Generic;
using System.Reflection;
using UnityEngine;

/// <summary>A test program's checks: counted, each failure printed.</summary>
static class Checks
{
    public static int Count, Failures;

    public static void Check(bool ok, string what)
    {
        Count++;
        if (!ok) { Failures++; Console.Error.WriteLine("FAILED: " + what); }
    }

    /// <summary>Whether two rotations are the same bit for bit (component by component).</summary>
    public static bool Same(Quaternion a, Quaternion b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }

    /// <summary>Calls a Unity message method (private, as Unity finds them by name).</summary>
    public static void Call(object target, string method)
    {
        target.GetType().GetMethod(method, BindingFlags.Instance | BindingFlags.NonPublic).Invoke(target, null);
    }
}

static class TestHumanoid
{
    /// <summary>Radians between two vectors, in double (atan2 of the cross and dot products).</summary>
    public static double Rad(Vector3 a, Vector3 b)
    {
        double cx = (double)a.y * b.z - (double)a.z * b.y, cy = (double)a.z * b.x - (double)a.x * b.z, cz = (double)a.x * b.y - (double)a.y * b.x;
        double dot = (double)a.x * b.x + (double)a.y * b.y + (double)a.z * b.z;
        return Math.Atan2(Math.Sqrt(cx * cx + cy * cy + cz * cz), dot);
    }

    /// <summary>Radians between two rotations, in double (each normalised first; atan2, not acos, near zero).</summary>
    public static double Rad(Quaternion a, Quaternion b)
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

    /// <summary>The right arm's direction at an elevation and plane (degrees), in Unity character space.</summary>
    public static Vector3 Direction(double elevationDeg, double planeDeg)
    {
        // Unity character space: x right, y up, z forward; plane 0 lateral, 90 forward.
        double e = elevationDeg * Math.PI / 180, p = planeDeg * Math.PI / 180;
        return new Vector3((float)(Math.Sin(e) * Math.Cos(p)), (float)-Math.Cos(e), (float)(Math.Sin(e) * Math.Sin(p)));
    }

    /// <summary>
    /// The worst difference (radians) between two characters' clavicles and
    /// upper arms over the clip, each posed and then moved by its shoulders.
    /// </summary>
    public static double WorstOverClip(Humanoid a, Action shouldersOfA, Humanoid b, Action shouldersOfB)
    {
        double worst = 0;
        foreach (var frame in Clip())
        {
            a.Pose(frame.Item1, frame.Item2);
            shouldersOfA();
            b.Pose(frame.Item1, frame.Item2);
            shouldersOfB();
            for (int side = 0; side < 2; side++)
            {
                worst = Math.Max(worst, Rad(a.Clavicle[side].rotation, b.Clavicle[side].rotation));
                worst = Math.Max(worst, Rad(a.UpperArm[side].rotation, b.UpperArm[side].rotation));
            }
        }
        return worst;
    }

    /// <summary>
    /// A clip (the right arm's direction in character space, the chest's sway
    /// in degrees): a frontal raise from arm down to overhead (frames 0-120), a
    /// forward raise back down (121-241), a walk's swing (242-482).
    /// </summary>
    public static List<Tuple<Vector3, float>> Clip()
    {
        var clip = new List<Tuple<Vector3, float>>();
        for (int i = 0; i <= 120; i++) clip.Add(Tuple.Create(Direction(2 + 173 * i / 120.0, 0), (float)(4 * Math.Sin(i * 0.1))));
        for (int i = 0; i <= 120; i++) clip.Add(Tuple.Create(Direction(175 - 170 * i / 120.0, 90), (float)(3 * Math.Cos(i * 0.07))));
        for (int i = 0; i <= 240; i++)
        {
            double swing = 25 * Math.Sin(i * Math.PI / 60);
            clip.Add(Tuple.Create(Direction(Math.Abs(swing) + 4, swing >= 0 ? 90 : -90), (float)(2 * Math.Sin(i * 0.05))));
        }
        return clip;
    }
}

/// <summary>
/// A humanoid in T-pose, its root turned and moved in the world, every bone
/// with its own axes; optionally below an armature turned and scaled as a
/// Blender or Mixamo file's is (−90° about x, 1/100).
/// </summary>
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
    /// <summary>Every transform below the root, parents first.</summary>
    public readonly List<Transform> Bones = new List<Transform>();

    Transform Bone(string name, Transform parent, Vector3 modelPosition, Quaternion modelAxes)
    {
        var bone = new GameObject(name).transform;
        Bones.Add(bone);
        bone.parent = parent;
        bone.position = Root.transform.rotation * modelPosition + Root.transform.position;
        bone.rotation = Root.transform.rotation * modelAxes;
        return bone;
    }

    public Humanoid(bool humanoidAvatar, bool armature = false)
    {
        Root = new GameObject("Character");
        Root.transform.position = new Vector3(3f, 0f, -2f);
        Root.transform.rotation = Quaternion.AngleAxis(30f, new Vector3(0, 1, 0));
        Animator = Root.AddComponent<Animator>();
        Transform top = Root.transform;
        if (armature)
        {
            top = Bone("Armature", Root.transform, Vector3.zero, Quaternion.AngleAxis(-90f, new Vector3(1, 0, 0)));
            top.localScale = new Vector3(0.01f, 0.01f, 0.01f);
        }
        var hips = Bone("Hips", top, new Vector3(0, 1.0f, 0), Quaternion.AngleAxis(90f, new Vector3(1, 0, 0)));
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
    /// A skinned mesh bound to every bone in the pose they hold now but the
    /// bones named in `leaveOut`, on a GameObject of its own under the root,
    /// moved and turned there (its bind poses, as an importer writes them:
    /// each bone's world-to-local matrix times the renderer's local-to-world).
    /// </summary>
    public SkinnedMeshRenderer BindMesh(string name, params string[] leaveOut)
    {
        var holder = new GameObject(name);
        holder.transform.parent = Root.transform;
        holder.transform.localPosition = new Vector3(0.1f, -0.05f, 0.2f);
        holder.transform.localRotation = Quaternion.AngleAxis(-25f, new Vector3(0.3f, 1, 0.2f));
        var renderer = holder.AddComponent<SkinnedMeshRenderer>();
        var bones = new List<Transform>();
        foreach (Transform bone in Bones) if (Array.IndexOf(leaveOut, bone.name) < 0) bones.Add(bone);
        renderer.bones = bones.ToArray();
        var bindposes = new Matrix4x4[bones.Count];
        for (int k = 0; k < bones.Count; k++) bindposes[k] = bones[k].worldToLocalMatrix * holder.transform.localToWorldMatrix;
        renderer.sharedMesh = new Mesh { bindposes = bindposes };
        return renderer;
    }

    /// <summary>
    /// What an Animator writes for one frame: a chest sway, the clavicles
    /// at their bind (unless `clavicles` is false: a clip with no curves for
    /// them, which leaves them as they are), each upper arm turned from its T-pose direction to
    /// `direction` (character space, the right side's; mirrored for the left).
    /// </summary>
    public void Pose(Vector3 direction, float swayDeg, bool clavicles = true)
    {
        Spine.localRotation = SpineBindLocal * Quaternion.AngleAxis(swayDeg, new Vector3(0.3f, 0.2f, 1f));
        Quaternion thoraxModel = Quaternion.Inverse(Root.transform.rotation) * UpperChest.rotation;
        Quaternion thoraxChange = thoraxModel * Quaternion.Inverse(ChestBindModel);
        ThoraxChange = thoraxChange;
        for (int side = 0; side < 2; side++)
        {
            if (clavicles) Clavicle[side].localRotation = ClavicleBindLocal[side];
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
