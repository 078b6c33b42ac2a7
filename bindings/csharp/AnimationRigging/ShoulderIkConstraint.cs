// SPDX-License-Identifier: MIT OR Apache-2.0
// shoulder-ik as a constraint of Unity's Animation Rigging package, so that
// the shoulders move inside the rig's stack, before the hand IK that must
// reach from the moved shoulder. Compiled only where the package is
// installed (the assembly's define constraint).
using System;
using System.Collections.Generic;
using UnityEngine;
using UnityEngine.Animations;
using UnityEngine.Animations.Rigging;

namespace ShoulderIk
{
    /// <summary>
    /// The bones of one side. The chest is the bone the clavicle hangs from
    /// (chest or upper chest); the forearm's position at the reference pose
    /// gives the upper arm's direction.
    /// </summary>
    [Serializable]
    public struct ShoulderIkConstraintData : IAnimationJobData
    {
        [Tooltip("The bone the clavicle hangs from (chest or upper chest).")]
        [SerializeField] Transform m_Chest;
        [SerializeField] Transform m_Clavicle;
        [SerializeField] Transform m_UpperArm;
        [Tooltip("The forearm (lower arm): where it starts at the reference pose gives the upper arm's direction.")]
        [SerializeField] Transform m_Forearm;
        [Tooltip("The side these bones are on (the character's own right or left).")]
        [NotKeyable, SerializeField] Side m_Side;
        [Tooltip("How the measured table is interpolated.")]
        [NotKeyable, SerializeField] Interpolation m_Interpolation;
        // Off (false, the value of a constraint added by script, without Reset, or
        // saved before the field existed): the skinned mesh's bind.
        [Tooltip("Take the reference pose from the pose the bones hold at the first build, not from the skinned mesh's bind (which is safe to build mid-animation; without a mesh bound to the bones the held pose is taken anyway).")]
        [NotKeyable, SerializeField] bool m_HeldPoseAsReference;

        public Transform chest { get { return m_Chest; } set { m_Chest = value; } }
        public Transform clavicle { get { return m_Clavicle; } set { m_Clavicle = value; } }
        public Transform upperArm { get { return m_UpperArm; } set { m_UpperArm = value; } }
        public Transform forearm { get { return m_Forearm; } set { m_Forearm = value; } }
        public Side side { get { return m_Side; } set { m_Side = value; } }
        public Interpolation interpolation { get { return m_Interpolation; } set { m_Interpolation = value; } }
        public bool heldPoseAsReference { get { return m_HeldPoseAsReference; } set { m_HeldPoseAsReference = value; } }

        /// <summary>Every bone set, each below the one before it.</summary>
        bool IAnimationJobData.IsValid()
        {
            return m_Chest != null && m_Clavicle != null && m_UpperArm != null && m_Forearm != null
                && m_Clavicle != m_Chest && m_UpperArm != m_Clavicle && m_Forearm != m_UpperArm
                && m_Clavicle.IsChildOf(m_Chest) && m_UpperArm.IsChildOf(m_Clavicle) && m_Forearm.IsChildOf(m_UpperArm);
        }

        void IAnimationJobData.SetDefaultValues()
        {
            m_Chest = null;
            m_Clavicle = null;
            m_UpperArm = null;
            m_Forearm = null;
            m_Side = Side.Right;
            m_Interpolation = Interpolation.SeedSquad;
            m_HeldPoseAsReference = false;
        }
    }

    /// <summary>
    /// The constraint's job: each frame, on the animation stream, the
    /// clavicle the data gives for the upper arm's direction, and the upper
    /// arm turned back to exactly the orientation the stream had (the chain
    /// closed). Holds the rig as a plain pointer (job structs hold no managed
    /// references); its binder keeps the rig alive.
    /// </summary>
    public struct ShoulderIkConstraintJob : IWeightedAnimationJob
    {
        public ReadOnlyTransformHandle chest;
        public ReadWriteTransformHandle clavicle;
        public ReadWriteTransformHandle upperArm;
        /// <summary>The side's rig; not created when its reference pose was refused (the bones then pass through).</summary>
        public UnmanagedRig rig;

        /// <summary>The constraint's weight: 0 the animation's clavicle, 1 the data's.</summary>
        public FloatProperty jobWeight { get; set; }

        public void ProcessRootMotion(AnimationStream stream) { }

        public void ProcessAnimation(AnimationStream stream)
        {
            float weight = jobWeight.Get(stream);
            if (weight > 0f && rig.IsCreated)
            {
                // World rotations: the rig's answers depend only on the
                // bones relative to each other, so the character's own turn
                // since the reference pose cancels.
                Quaternion chestRotation = chest.GetRotation(stream);
                RigInput input = new RigInput
                {
                    Thorax = chestRotation.ToSik(),
                    UpperArm = upperArm.GetRotation(stream).ToSik(),
                    ClavicleLocal = (Quaternion.Inverse(chestRotation) * clavicle.GetRotation(stream)).ToSik(),
                    Weight = Math.Min(weight, 1f),
                };
                RigOutput output;
                if (rig.TryEvaluate(ref input, out output) == Status.Ok)
                {
                    Quaternion clavicleRotation = chestRotation * output.ClavicleLocal.ToUnity();
                    clavicle.SetRotation(stream, clavicleRotation);
                    upperArm.SetRotation(stream, clavicleRotation * output.UpperArmLocal.ToUnity());
                    return;
                }
            }
            AnimationRuntimeUtils.PassThrough(stream, clavicle);
            AnimationRuntimeUtils.PassThrough(stream, upperArm);
        }
    }

    /// <summary>
    /// Builds the job when the Rig Builder builds its graph: the rig's
    /// reference pose is the skinned meshes' bind (the pose they were bound
    /// in) where a mesh is bound to the bones, unless the data asks for the
    /// held pose; else
    /// the pose the bones hold the first time it builds (as imported, before the
    /// Animator's first update, when the Rig Builder is enabled with the
    /// character); kept by the constraint for every later build (a Rig
    /// Builder enabled again mid-animation, a rebind), until
    /// ShoulderIkConstraint.ForgetReferencePose. Keeps each job's rig alive
    /// until the job is destroyed. Called on the main thread.
    /// </summary>
    public class ShoulderIkConstraintJobBinder : AnimationJobBinder<ShoulderIkConstraintJob, ShoulderIkConstraintData>
    {
        static readonly Dictionary<UnmanagedRig, Rig> rigs = new Dictionary<UnmanagedRig, Rig>();

        /// <summary>How many jobs' rigs are alive.</summary>
        public static int LiveRigs { get { return rigs.Count; } }

        public override ShoulderIkConstraintJob Create(Animator animator, ref ShoulderIkConstraintData data, Component component)
        {
            ShoulderIkConstraintJob job = new ShoulderIkConstraintJob();
            job.chest = ReadOnlyTransformHandle.Bind(animator, data.chest);
            job.clavicle = ReadWriteTransformHandle.Bind(animator, data.clavicle);
            job.upperArm = ReadWriteTransformHandle.Bind(animator, data.upperArm);
            ShoulderIkConstraint owner = component as ShoulderIkConstraint;
            RigDesc? kept = owner != null ? owner.referencePose : null;
            RigDesc? meshBind = !kept.HasValue && !data.heldPoseAsReference
                ? UnityRigs.MeshBindPose(animator.transform, data.chest, data.clavicle, data.upperArm, data.forearm) : null;
            RigDesc reference = kept.HasValue ? kept.Value : meshBind.HasValue ? meshBind.Value
                : UnityRigs.CurrentPose(animator.transform, data.chest, data.clavicle, data.upperArm, data.forearm);
            try
            {
                Rig rig = new Rig(UnityRigs.SharedSolver(data.side, data.interpolation), reference);
                job.rig = rig.Unmanaged;
                rigs.Add(job.rig, rig);
                if (owner != null && !kept.HasValue)
                {
                    owner.referencePose = reference;
                    owner.referencePoseSource = meshBind.HasValue ? BindPoseSource.SkinnedMesh : BindPoseSource.CurrentPose;
                }
            }
            catch (ShoulderIkException e)
            {
                Debug.LogWarning("shoulder-ik: the " + (data.side == Side.Right ? "right" : "left") +
                                 " shoulder constraint's reference pose was refused (its bones pass through): " + e.Message);
            }
            return job;
        }

        public override void Destroy(ShoulderIkConstraintJob job)
        {
            Rig rig;
            if (job.rig.IsCreated && rigs.TryGetValue(job.rig, out rig))
            {
                rigs.Remove(job.rig);
                rig.Dispose();
            }
        }
    }

    /// <summary>
    /// Natural shoulders as an Animation Rigging constraint, one per side:
    /// put it in the character's Rig before the Two Bone IK constraints of
    /// the hands, so that they reach from the moved shoulders. Its weight
    /// blends from the animation's clavicle (0) to the data's (1); the upper
    /// arm keeps the animation's orientation. "Find Humanoid Bones" in its
    /// context menu fills the bones of its side from a Humanoid avatar.
    /// </summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("Animation Rigging/shoulder-ik Shoulder Constraint")]
    public class ShoulderIkConstraint : RigConstraint<ShoulderIkConstraintJob, ShoulderIkConstraintData, ShoulderIkConstraintJobBinder>
    {
        /// <summary>The reference pose its first build took (character space), kept for later builds.</summary>
        internal RigDesc? referencePose;
        internal BindPoseSource referencePoseSource;

        /// <summary>Whether a build has taken the reference pose.</summary>
        public bool HasReferencePose { get { return referencePose.HasValue; } }

        /// <summary>Where the kept reference pose came from (None before a build has taken one).</summary>
        public BindPoseSource ReferencePoseSource { get { return referencePose.HasValue ? referencePoseSource : BindPoseSource.None; } }

        /// <summary>
        /// Lets the next build of the Rig Builder take the reference pose
        /// again (from the skinned meshes, or, without them, the pose held
        /// then: call it while the character holds its reference pose, before
        /// that build).
        /// </summary>
        public void ForgetReferencePose() { referencePose = null; }

        /// <summary>
        /// Fills the chest, clavicle, upper arm and forearm of the constraint's
        /// side from the Humanoid avatar of the Animator above it (the chest:
        /// the clavicle's parent). Returns false, changing nothing, without a
        /// Humanoid Animator or when the avatar lacks one of the bones.
        /// </summary>
        public bool FindHumanoidBones()
        {
            Transform clavicle, upperArm, forearm;
            UnityRigs.HumanoidArm(GetComponentInParent<Animator>(), m_Data.side, out clavicle, out upperArm, out forearm);
            if (clavicle == null || clavicle.parent == null || upperArm == null || forearm == null) return false;
#if UNITY_EDITOR
            UnityEditor.Undo.RecordObject(this, "Find Humanoid Bones");
#endif
            m_Data.chest = clavicle.parent;
            m_Data.clavicle = clavicle;
            m_Data.upperArm = upperArm;
            m_Data.forearm = forearm;
            return true;
        }

        /// <summary>The context menu's item: FindHumanoidBones, with a warning when it finds none.</summary>
        [ContextMenu("Find Humanoid Bones")]
        void FindHumanoidBonesFromMenu()
        {
            if (!FindHumanoidBones())
                Debug.LogWarning("shoulder-ik: no Humanoid Animator above " + name + ", or its avatar lacks the " +
                                 (m_Data.side == Side.Right ? "right" : "left") + " clavicle, upper arm or forearm");
        }
    }
}
