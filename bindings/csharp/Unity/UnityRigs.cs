// SPDX-License-Identifier: MIT OR Apache-2.0
// What the component and the Animation Rigging constraint share: one solver
// per side and interpolation, and a rig's reference pose from a character's
// avatar or its current pose.
using System.Collections.Generic;
using UnityEngine;

namespace ShoulderIk
{
    /// <summary>Where a rig's bind pose came from.</summary>
    public enum BindPoseSource
    {
        /// <summary>No rig (the side is off, its bones are missing, or its pose was refused).</summary>
        None,
        /// <summary>The Animator's avatar: the pose its skeleton was configured in.</summary>
        Avatar,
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
            RigDesc desc = RigDesc.Default;
            desc.Axes = AxesKind.Unity;
            desc.Thorax = BoneOf(root, thorax);
            desc.Clavicle = BoneOf(root, clavicle);
            desc.UpperArm = BoneOf(root, upperArm);
            desc.Elbow = root.InverseTransformPoint(forearm.position).ToSik();
            return desc;
        }

        /// <summary>
        /// The bones' pose in the animator's avatar as a rig's reference pose:
        /// the pose its skeleton was configured in (the model's rest pose, or
        /// the T-pose the avatar's configuration enforced), in the space of
        /// the animator's transform, Unity axes, whatever pose the bones hold
        /// now; so that a rig built mid-animation (a component switched on
        /// while the character plays) has the reference it would have had at
        /// the start. Null when the animator has no valid avatar, or its
        /// skeleton lacks one of the bones or a bone between them and the
        /// animator's transform (looked up by name, the first of a name): then
        /// use CurrentPose while the character holds its reference pose.
        /// </summary>
        public static RigDesc? AvatarPose(Animator animator, Transform thorax, Transform clavicle, Transform upperArm,
                                          Transform forearm)
        {
            if (animator == null || animator.avatar == null || !animator.avatar.isValid) return null;
            SkeletonBone[] skeleton = animator.avatar.humanDescription.skeleton;
            if (skeleton == null || skeleton.Length == 0) return null;
            var byName = new Dictionary<string, SkeletonBone>();
            foreach (SkeletonBone bone in skeleton)
                if (bone.name != null && !byName.ContainsKey(bone.name)) byName.Add(bone.name, bone);
            Transform root = animator.transform;
            RestPose chest, shoulder, arm, elbow;
            if (!RestPose.Of(root, thorax, byName, out chest) || !RestPose.Of(root, clavicle, byName, out shoulder)
                || !RestPose.Of(root, upperArm, byName, out arm) || !RestPose.Of(root, forearm, byName, out elbow))
                return null;
            RigDesc desc = RigDesc.Default;
            desc.Axes = AxesKind.Unity;
            desc.Thorax = chest.Bone;
            desc.Clavicle = shoulder.Bone;
            desc.UpperArm = arm.Bone;
            desc.Elbow = elbow.Position.ToSik();
            return desc;
        }

        /// <summary>A bone's rest pose in its character's space, from the avatar's skeleton.</summary>
        struct RestPose
        {
            public Quaternion Rotation;
            public Vector3 Position, Scale;

            public Bone Bone { get { return new Bone(Rotation.ToSik(), Position.ToSik()); } }

            /// <summary>
            /// The skeleton's local poses composed from below `root` down to
            /// `bone` (scale as Unity composes it for unrotated or uniform
            /// scales); false when `bone` is not below `root` or a bone on
            /// the way is not in the skeleton.
            /// </summary>
            public static bool Of(Transform root, Transform bone, Dictionary<string, SkeletonBone> skeleton, out RestPose pose)
            {
                pose = new RestPose { Rotation = Quaternion.identity, Position = Vector3.zero, Scale = Vector3.one };
                var chain = new List<SkeletonBone>();
                Transform at = bone;
                for (; at != null && at != root; at = at.parent)
                {
                    SkeletonBone rest;
                    if (!skeleton.TryGetValue(at.name, out rest)) return false;
                    chain.Add(rest);
                }
                if (at != root) return false;
                for (int index = chain.Count - 1; index >= 0; index--)
                {
                    SkeletonBone rest = chain[index];
                    pose.Position = pose.Position + pose.Rotation * Vector3.Scale(pose.Scale, rest.position);
                    pose.Rotation = pose.Rotation * rest.rotation;
                    pose.Scale = Vector3.Scale(pose.Scale, rest.scale);
                }
                return true;
            }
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
