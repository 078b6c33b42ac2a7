// SPDX-License-Identifier: MIT OR Apache-2.0
// A component that puts the data's shoulder girdle on a character: add it next
// to the Animator, and the clavicles follow the arms as measured shoulders do.
using System;
using UnityEngine;

namespace ShoulderIk
{
    /// <summary>
    /// Natural shoulders for a Humanoid (or any) character, on shoulder-ik's
    /// rig mode. When first enabled it takes the bind pose from the
    /// character's skinned meshes (the pose they were bound in), so that it
    /// may be switched on at any moment of the animation; a side whose bones
    /// no skinned mesh is bound to (or with "Bind Pose From Mesh" off) takes
    /// the pose the character holds then (the imported rest pose, before the
    /// Animator's first update); CaptureBindPose() takes the pose held when
    /// called. After the Animator, each frame, it reads each upper arm's
    /// animated rotation, asks the rig for the clavicle the data gives for
    /// that arm, and writes the clavicle's rotation and the upper arm's (the
    /// upper arm keeps exactly its animated orientation: the chain is
    /// closed). Bones come from the Humanoid avatar, or from the fields below
    /// for generic rigs. Rotations cross to the library in the character's
    /// own space (its root transform's), in Unity axes; the library converts
    /// them.
    /// Runs early in LateUpdate (execution order -50), so that hand IK that
    /// runs later in LateUpdate sees the new shoulders. Animation Rigging's
    /// constraints and the Animator's IK pass run before any LateUpdate:
    /// with them, use ShoulderIkConstraint in the Rig instead.
    /// </summary>
    [DisallowMultipleComponent]
    [DefaultExecutionOrder(-50)]
    [AddComponentMenu("Animation/shoulder-ik Shoulders")]
    public class ShoulderIkShoulders : MonoBehaviour
    {
        [Tooltip("The character's Animator; its Humanoid avatar names the bones. Empty: this GameObject's.")]
        public Animator animator;

        [Header("Sides")]
        public bool rightSide = true;
        public bool leftSide = true;
        [Tooltip("0: the animation's clavicle, 1: the data's, between: a blend.")]
        [Range(0f, 1f)] public float rightWeight = 1f;
        [Range(0f, 1f)] public float leftWeight = 1f;

        [Header("Method")]
        [Tooltip("How the measured table is interpolated (README, \"Interpolation\").")]
        public Interpolation interpolation = Interpolation.SeedSquad;
        [Tooltip("Build the rigs when the component is first enabled (else call CaptureBindPose).")]
        public bool captureOnEnable = true;
        [Tooltip("On enable, the bind pose from the skinned meshes (safe to enable mid-animation); a side no mesh is bound to, or off: the pose held on enable.")]
        public bool bindPoseFromMesh = true;

        [Header("Bones for generic rigs (empty: from the Humanoid avatar)")]
        [Tooltip("The bone the clavicles hang from (chest or upper chest). Empty: the right clavicle's parent.")]
        public Transform chest;
        public Transform rightClavicle, rightUpperArm, rightForearm;
        public Transform leftClavicle, leftUpperArm, leftForearm;

        /// <summary>
        /// One side's bones and rig (its solver is the shared one, UnityRigs),
        /// with the bind pose it was built from and its interpolation, so that
        /// another interpolation rebuilds it from the same bind.
        /// </summary>
        sealed class Arm
        {
            public Transform Thorax, Clavicle, UpperArm, Forearm;
            public Rig Rig;
            public RigDesc Bind;
            public Interpolation BuiltWith;
            /// <summary>The animation's clavicle this frame (relative to the thorax), read before the first round.</summary>
            public Quaternion AnimatedClavicle = Quaternion.identity;
            /// <summary>
            /// The clavicle's local rotation as the component last wrote it
            /// (null when it did not write it last frame): found unchanged,
            /// the Animator did not write it (a clip with no curve for it),
            /// so the frame's animated clavicle is the one read before.
            /// </summary>
            public Quaternion? WrittenClavicle;
            /// <summary>Whether the last frame's call failed and was reported (one warning per run of failures).</summary>
            public bool Failing;
            /// <summary>Where the rig's bind pose came from (None: no rig).</summary>
            public BindPoseSource Source;
            public void Release()
            {
                if (Rig != null) Rig.Dispose();
                Rig = null;
            }
        }

        readonly Arm[] arms = { new Arm(), new Arm() };
        bool captured;

        /// <summary>Whether a bind pose is captured and the rigs are ready.</summary>
        public bool IsReady { get { return captured; } }

        /// <summary>Where a side's rig took its bind pose from (None: the side has no rig).</summary>
        public BindPoseSource BindPoseOf(Side side) { return arms[side == Side.Right ? 0 : 1].Source; }

        void OnEnable()
        {
            if (captureOnEnable && !captured) Build(bindPoseFromMesh);
        }

        void OnDestroy()
        {
            ReleaseRigs();
            captured = false;
        }

        /// <summary>
        /// Takes the character's current pose as the bind pose of both sides
        /// (call it while the character holds its reference pose) and builds
        /// their rigs (a side switched off too, so that it may be switched on
        /// later). Returns false, with a warning for each side switched on,
        /// when bones are missing or the library refuses the pose.
        /// </summary>
        public bool CaptureBindPose()
        {
            return Build(false);
        }

        /// <summary>Builds both sides' rigs, each from a skinned mesh's bind where asked and found, else the current pose.</summary>
        bool Build(bool fromMesh)
        {
            ReleaseRigs();
            captured = false;
            Animator source = animator != null ? animator : GetComponent<Animator>();
            Transform root = source != null ? source.transform : transform;
            for (int index = 0; index < 2; index++)
            {
                bool right = index == 0;
                bool wanted = right ? rightSide : leftSide;
                Arm arm = arms[index];
                Transform avatarClavicle, avatarUpperArm, avatarForearm;
                UnityRigs.HumanoidArm(source, right ? Side.Right : Side.Left, out avatarClavicle, out avatarUpperArm, out avatarForearm);
                arm.Clavicle = Pick(right ? rightClavicle : leftClavicle, avatarClavicle);
                arm.UpperArm = Pick(right ? rightUpperArm : leftUpperArm, avatarUpperArm);
                arm.Forearm = Pick(right ? rightForearm : leftForearm, avatarForearm);
                arm.Thorax = chest != null ? chest : (arm.Clavicle != null ? arm.Clavicle.parent : null);
                if (arm.Thorax == null || arm.Clavicle == null || arm.UpperArm == null || arm.Forearm == null)
                {
                    if (wanted) Debug.LogWarning("shoulder-ik: the " + (right ? "right" : "left") +
                                     " side's chest, clavicle, upper arm or forearm bone is missing; that side stays off.");
                    continue;
                }
                RigDesc? meshBind = fromMesh
                    ? UnityRigs.MeshBindPose(root, arm.Thorax, arm.Clavicle, arm.UpperArm, arm.Forearm) : null;
                RigDesc bind = meshBind.HasValue ? meshBind.Value
                    : UnityRigs.CurrentPose(root, arm.Thorax, arm.Clavicle, arm.UpperArm, arm.Forearm);
                try
                {
                    arm.Rig = new Rig(UnityRigs.SharedSolver(right ? Side.Right : Side.Left, interpolation), bind);
                    arm.Bind = bind;
                    arm.BuiltWith = interpolation;
                    arm.Source = meshBind.HasValue ? BindPoseSource.SkinnedMesh : BindPoseSource.CurrentPose;
                }
                catch (ShoulderIkException e)
                {
                    if (wanted) Debug.LogWarning("shoulder-ik: the " + (right ? "right" : "left") + " side's bind pose was refused: " + e.Message);
                    arm.Release();
                }
            }
            captured = arms[0].Rig != null || arms[1].Rig != null;
            return captured;
        }

        void LateUpdate()
        {
            if (!captured) return;
            foreach (Arm arm in arms)
            {
                if (arm.Rig == null) continue;
                // Quaternion.Equals compares exactly (== would within a tolerance).
                bool animated = !arm.WrittenClavicle.HasValue || !arm.WrittenClavicle.Value.Equals(arm.Clavicle.localRotation);
                if (animated) arm.AnimatedClavicle = Quaternion.Inverse(arm.Thorax.rotation) * arm.Clavicle.rotation;
                arm.WrittenClavicle = null;
            }
            ApplyShoulders();
        }

        /// <summary>
        /// Evaluates the shoulders on the pose the bones hold now: what
        /// LateUpdate does after the Animator. Call it again after your own
        /// hand IK (later in LateUpdate), then run the IK once more, so that
        /// the clavicle follows the arm as the IK left it (docs/rigging.md,
        /// "With hand IK"); a weight below 1 blends with the animation's
        /// clavicle of this frame, as the first round did.
        /// </summary>
        public void ApplyShoulders()
        {
            if (!captured) return;
            Animator source = animator != null ? animator : GetComponent<Animator>();
            Quaternion rootInverse = Quaternion.Inverse((source != null ? source.transform : transform).rotation);
            for (int index = 0; index < 2; index++)
            {
                Arm arm = arms[index];
                float weight = index == 0 ? rightWeight : leftWeight;
                if (arm.Rig == null || !(index == 0 ? rightSide : leftSide) || !(weight > 0f)) continue;
                if (arm.BuiltWith != interpolation) Rebuild(arm, index == 0 ? Side.Right : Side.Left);
                // The animation's pose, in the character's own space.
                Quaternion thorax = rootInverse * arm.Thorax.rotation;
                Quaternion upperArm = rootInverse * arm.UpperArm.rotation;
                RigInput input = new RigInput
                {
                    Thorax = thorax.ToSik(),
                    UpperArm = upperArm.ToSik(),
                    ClavicleLocal = arm.AnimatedClavicle.ToSik(),
                    Weight = Math.Min(weight, 1f),
                };
                RigOutput output;
                try
                {
                    output = arm.Rig.Evaluate(input);
                    arm.Failing = false;
                }
                catch (ShoulderIkException e)
                {
                    // The bones keep the animation's pose; one warning until a frame succeeds again.
                    if (!arm.Failing)
                        Debug.LogWarning("shoulder-ik: the " + (index == 0 ? "right" : "left") +
                                         " side keeps the animation's pose while its frames are refused: " + e.Message);
                    arm.Failing = true;
                    continue;
                }
                // Through world rotations, so that any parent chain is right:
                // the clavicle relative to the thorax bone, the upper arm
                // relative to the clavicle.
                arm.Clavicle.rotation = arm.Thorax.rotation * output.ClavicleLocal.ToUnity();
                arm.UpperArm.rotation = arm.Clavicle.rotation * output.UpperArmLocal.ToUnity();
                arm.WrittenClavicle = arm.Clavicle.localRotation;
            }
        }

        /// <summary>
        /// The side's rig on the shared solver of the interpolation now
        /// chosen, from the same bind pose (which the pose held now may not
        /// be); on failure, a warning, and the rig of the last one kept.
        /// </summary>
        void Rebuild(Arm arm, Side side)
        {
            arm.BuiltWith = interpolation;
            try
            {
                Rig rig = new Rig(UnityRigs.SharedSolver(side, interpolation), arm.Bind);
                arm.Release();
                arm.Rig = rig;
            }
            catch (ShoulderIkException e)
            {
                Debug.LogWarning("shoulder-ik: the " + (side == Side.Right ? "right" : "left") +
                                 " side's rig for " + interpolation + " was refused (the last one kept): " + e.Message);
            }
        }

        void ReleaseRigs()
        {
            foreach (Arm arm in arms)
            {
                arm.Release();
                arm.Source = BindPoseSource.None;
            }
        }

        /// <summary>The bone given in the component's field, else the avatar's.</summary>
        static Transform Pick(Transform given, Transform avatar)
        {
            return given != null ? given : avatar;
        }
    }
}
