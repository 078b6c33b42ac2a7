// SPDX-License-Identifier: MIT OR Apache-2.0
// What the component and the Animation Rigging constraint share: one solver
// per side and interpolation, and a rig's reference pose from a character's
// skinned meshes (their bind) or its current pose.
using System;
using System.Collections.Generic;
using UnityEngine;

namespace ShoulderIk
{
    /// <summary>Where a rig's bind pose came from.</summary>
    public enum BindPoseSource
    {
        /// <summary>No rig (the side is off, its bones are missing, or its pose was refused).</summary>
        None,
        /// <summary>A skinned mesh's bind: the pose it was bound in (UnityRigs.MeshBindPose).</summary>
        SkinnedMesh,
        /// <summary>The pose the bones held when the rig was built.</summary>
        CurrentPose,
    }

    /// <summary>
    /// Rigs from Unity transforms. Building a solver fits its fast paths
    /// (tens of milliseconds), a rig takes microseconds, and a rig keeps its
    /// own reference to its solver's data: so one solver per side and
    /// interpolation serves every character, built when first asked for and
    /// kept for the program's life (immutable and thread-safe, about 240 KB
    /// each, six at most).
    /// </summary>
    public static class UnityRigs
    {
        static readonly Dictionary<int, Solver> solvers = new Dictionary<int, Solver>();

        /// <summary>The shared solver of a side and interpolation (thread-safe).</summary>
        public static Solver SharedSolver(Side side, Interpolation interpolation)
        {
            int key = (int)side * 16 + (int)interpolation;
            lock (solvers)
            {
                Solver solver;
                if (!solvers.TryGetValue(key, out solver))
                {
                    Options options = Options.Default;
                    options.Side = side;
                    options.Interpolation = interpolation;
                    solver = new Solver(options);
                    solvers.Add(key, solver);
                }
                return solver;
            }
        }

        /// <summary>
        /// A rig whose reference (bind) pose is the pose the bones hold now,
        /// in the space of `root` (the character's Animator transform) and
        /// Unity axes, for the shared solver of `side` and `interpolation`.
        /// Throws ShoulderIkException when the library refuses the pose (for
        /// example a clavicle on the other side of the chest from `side`).
        /// </summary>
        public static Rig FromCurrentPose(Transform root, Transform thorax, Transform clavicle, Transform upperArm,
                                          Transform forearm, Side side, Interpolation interpolation)
        {
            return new Rig(SharedSolver(side, interpolation), CurrentPose(root, thorax, clavicle, upperArm, forearm));
        }

        /// <summary>
        /// The bones' current pose as a rig's reference pose: rotations and
        /// positions in the space of `root`, Unity axes (a character moved or
        /// turned since keeps the same description).
        /// </summary>
        public static RigDesc CurrentPose(Transform root, Transform thorax, Transform clavicle, Transform upperArm,
                                          Transform forearm)
        {
            return Desc(BoneOf(root, thorax), BoneOf(root, clavicle), BoneOf(root, upperArm),
                        root.InverseTransformPoint(forearm.position));
        }

        /// <summary>A reference pose in Unity axes from its bones (the space of the character's root).</summary>
        static RigDesc Desc(Bone thorax, Bone clavicle, Bone upperArm, Vector3 elbow)
        {
            RigDesc desc = RigDesc.Default;
            desc.Axes = AxesKind.Unity;
            desc.Thorax = thorax;
            desc.Clavicle = clavicle;
            desc.UpperArm = upperArm;
            desc.Elbow = elbow.ToSik();
            return desc;
        }

        /// <summary>
        /// The bones' bind pose as a rig's reference pose: the pose a skinned
        /// mesh below `root` (the character's Animator transform) was bound
        /// in, read from the first SkinnedMeshRenderer whose bones include
        /// all four (its mesh's bind poses, with the renderer where it is
        /// now), in the space of `root`, Unity axes, whatever pose the bones
        /// hold now: so that a rig built mid-animation (a component switched
        /// on while the character plays) has the reference it would have had
        /// at the start. Null when no skinned mesh is bound to all four: then
        /// use CurrentPose while the character holds its reference pose.
        /// </summary>
        public static RigDesc? MeshBindPose(Transform root, Transform thorax, Transform clavicle, Transform upperArm,
                                            Transform forearm)
        {
            if (root == null) return null;
            Transform[] wanted = { thorax, clavicle, upperArm, forearm };
            foreach (SkinnedMeshRenderer renderer in root.GetComponentsInChildren<SkinnedMeshRenderer>(true))
            {
                Mesh mesh = renderer.sharedMesh;
                Transform[] bones = renderer.bones;
                if (mesh == null || bones == null) continue;
                Matrix4x4[] bindposes = mesh.bindposes;
                Matrix4x4 rendererInRoot = root.worldToLocalMatrix * renderer.transform.localToWorldMatrix;
                var inRoot = new Matrix4x4[wanted.Length];
                bool found = true;
                for (int k = 0; k < wanted.Length && found; k++)
                {
                    int index = Array.IndexOf(bones, wanted[k]);
                    found = wanted[k] != null && index >= 0 && index < bindposes.Length;
                    // A bind pose maps the renderer's space to the bone's at the bind.
                    if (found) inRoot[k] = rendererInRoot * bindposes[index].inverse;
                }
                if (!found) continue;
                return Desc(BoneOf(inRoot[0]), BoneOf(inRoot[1]), BoneOf(inRoot[2]), inRoot[3].MultiplyPoint3x4(Vector3.zero));
            }
            return null;
        }

        /// <summary>A bone's rotation and position from its matrix (its axes' directions: scale left out).</summary>
        static Bone BoneOf(Matrix4x4 bone)
        {
            Quaternion rotation = Quaternion.LookRotation(bone.GetColumn(2), bone.GetColumn(1));
            return new Bone(rotation.ToSik(), bone.MultiplyPoint3x4(Vector3.zero).ToSik());
        }

        /// <summary>
        /// A Humanoid avatar's arm bones of a side: the clavicle (Unity's
        /// "shoulder"), the upper arm and the lower arm; null without a
        /// Humanoid Animator, or where the avatar has no such bone. The
        /// avatar's "shoulder" is optional: where it is not mapped, the
        /// upper arm's parent is the clavicle, unless that parent is one of
        /// the avatar's spine, chest or neck bones (an arm hung straight on
        /// the chest has no clavicle to move).
        /// </summary>
        public static void HumanoidArm(Animator animator, Side side,
                                       out Transform clavicle, out Transform upperArm, out Transform forearm)
        {
            bool human = animator != null && animator.isHuman;
            bool right = side == Side.Right;
            clavicle = human ? animator.GetBoneTransform(right ? HumanBodyBones.RightShoulder : HumanBodyBones.LeftShoulder) : null;
            upperArm = human ? animator.GetBoneTransform(right ? HumanBodyBones.RightUpperArm : HumanBodyBones.LeftUpperArm) : null;
            forearm = human ? animator.GetBoneTransform(right ? HumanBodyBones.RightLowerArm : HumanBodyBones.LeftLowerArm) : null;
            if (clavicle == null && upperArm != null && upperArm.parent != null && upperArm.parent != animator.transform)
            {
                Transform parent = upperArm.parent;
                bool trunk = false;
                foreach (HumanBodyBones bone in TrunkBones) trunk |= animator.GetBoneTransform(bone) == parent;
                if (!trunk) clavicle = parent;
            }
        }

        /// <summary>The avatar's bones an unmapped clavicle cannot be.</summary>
        static readonly HumanBodyBones[] TrunkBones =
        {
            HumanBodyBones.Hips, HumanBodyBones.Spine, HumanBodyBones.Chest, HumanBodyBones.UpperChest, HumanBodyBones.Neck,
        };

        static Bone BoneOf(Transform root, Transform bone)
        {
            Quaternion rotation = Quaternion.Inverse(root.rotation) * bone.rotation;
            return new Bone(rotation.ToSik(), root.InverseTransformPoint(bone.position).ToSik());
        }
    }
}
