// SPDX-License-Identifier: MIT OR Apache-2.0
// What the component and the Animation Rigging constraint share: one solver
// per side and interpolation, and a rig from a character's current pose.
using System.Collections.Generic;
using UnityEngine;

namespace ShoulderIk
{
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
            RigDesc desc = RigDesc.Default;
            desc.Axes = AxesKind.Unity;
            desc.Thorax = BoneOf(root, thorax);
            desc.Clavicle = BoneOf(root, clavicle);
            desc.UpperArm = BoneOf(root, upperArm);
            desc.Elbow = root.InverseTransformPoint(forearm.position).ToSik();
            return desc;
        }

        /// <summary>
        /// A Humanoid avatar's arm bones of a side: the clavicle (Unity's
        /// "shoulder"), the upper arm and the lower arm; null without a
        /// Humanoid Animator, or where the avatar has no such bone.
        /// </summary>
        public static void HumanoidArm(Animator animator, Side side,
                                       out Transform clavicle, out Transform upperArm, out Transform forearm)
        {
            bool human = animator != null && animator.isHuman;
            bool right = side == Side.Right;
            clavicle = human ? animator.GetBoneTransform(right ? HumanBodyBones.RightShoulder : HumanBodyBones.LeftShoulder) : null;
            upperArm = human ? animator.GetBoneTransform(right ? HumanBodyBones.RightUpperArm : HumanBodyBones.LeftUpperArm) : null;
            forearm = human ? animator.GetBoneTransform(right ? HumanBodyBones.RightLowerArm : HumanBodyBones.LeftLowerArm) : null;
        }

        static Bone BoneOf(Transform root, Transform bone)
        {
            Quaternion rotation = Quaternion.Inverse(root.rotation) * bone.rotation;
            return new Bone(rotation.ToSik(), root.InverseTransformPoint(bone.position).ToSik());
        }
    }
}
