// SPDX-License-Identifier: MIT OR Apache-2.0
// A minimal stand-in for the types of Unity's Animation Rigging package (and
// the animation-job types under it) that the shoulder constraint uses, so that
// it compiles and runs on Mono here. Not Unity's code: the same names and
// signatures, with an animation stream that is the scene itself (handles read
// and write the stand-in Transforms) and a constraint base that builds its job
// as the package's does (binder, then the weight property). Tests only.
using System;

namespace UnityEngine.Animations
{
    /// <summary>The stream a job reads and writes; here, the scene's transforms themselves.</summary>
    public struct AnimationStream { }

    public interface IAnimationJob
    {
        void ProcessAnimation(AnimationStream stream);
        void ProcessRootMotion(AnimationStream stream);
    }
}

namespace UnityEngine.Animations.Rigging
{
    using UnityEngine.Animations;

    public interface IWeightedAnimationJob : IAnimationJob
    {
        FloatProperty jobWeight { get; set; }
    }

    public interface IAnimationJobData
    {
        bool IsValid();
        void SetDefaultValues();
    }

    /// <summary>An animatable float: here, read from a function (the constraint's weight).</summary>
    public struct FloatProperty
    {
        internal Func<float> source;
        public float Get(AnimationStream stream) { return source(); }
    }

    public struct ReadWriteTransformHandle
    {
        Transform transform;

        public static ReadWriteTransformHandle Bind(Animator animator, Transform transform)
        {
            if (transform == null) throw new ArgumentNullException("transform");
            if (!transform.IsChildOf(animator.transform))
                throw new InvalidOperationException("Transform '" + transform.name + "' is not a child of the Animator hierarchy");
            return new ReadWriteTransformHandle { transform = transform };
        }

        public Quaternion GetRotation(AnimationStream stream) { return transform.rotation; }
        public void SetRotation(AnimationStream stream, Quaternion rotation) { transform.rotation = rotation; }
        public Quaternion GetLocalRotation(AnimationStream stream) { return transform.localRotation; }
        public void SetLocalRotation(AnimationStream stream, Quaternion rotation) { transform.localRotation = rotation; }
        public void GetLocalTRS(AnimationStream stream, out Vector3 position, out Quaternion rotation, out Vector3 scale)
        {
            position = transform.localPosition;
            rotation = transform.localRotation;
            scale = Vector3.one;
        }
        public void SetLocalTRS(AnimationStream stream, Vector3 position, Quaternion rotation, Vector3 scale, bool useMask = false)
        {
            transform.localPosition = position;
            transform.localRotation = rotation;
        }
    }

    public struct ReadOnlyTransformHandle
    {
        Transform transform;

        public static ReadOnlyTransformHandle Bind(Animator animator, Transform transform)
        {
            if (transform == null) throw new ArgumentNullException("transform");
            return new ReadOnlyTransformHandle { transform = transform };
        }

        public Quaternion GetRotation(AnimationStream stream) { return transform.rotation; }
        public Quaternion GetLocalRotation(AnimationStream stream) { return transform.localRotation; }
    }

    public static class AnimationRuntimeUtils
    {
        public static void PassThrough(AnimationStream stream, ReadWriteTransformHandle handle)
        {
            Vector3 position, scale;
            Quaternion rotation;
            handle.GetLocalTRS(stream, out position, out rotation, out scale);
            handle.SetLocalTRS(stream, position, rotation, scale);
        }
    }

    public abstract class AnimationJobBinder<TJob, TData>
        where TJob : struct, IAnimationJob
        where TData : struct, IAnimationJobData
    {
        public abstract TJob Create(Animator animator, ref TData data, Component component);
        public abstract void Destroy(TJob job);
        public virtual void Update(TJob job, ref TData data) { }
    }

    /// <summary>The package's constraint base: its weight and data, and the job built from them.</summary>
    public class RigConstraint<TJob, TData, TBinder> : MonoBehaviour
        where TJob : struct, IWeightedAnimationJob
        where TData : struct, IAnimationJobData
        where TBinder : AnimationJobBinder<TJob, TData>, new()
    {
        protected float m_Weight = 1f;
        protected TData m_Data;
        static readonly TBinder s_Binder = new TBinder();

        public void Reset()
        {
            m_Weight = 1f;
            m_Data.SetDefaultValues();
        }

        public bool IsValid() { return m_Data.IsValid(); }
        public ref TData data { get { return ref m_Data; } }
        public float weight { get { return m_Weight; } set { m_Weight = Math.Max(0f, Math.Min(1f, value)); } }

        public IAnimationJob CreateJob(Animator animator)
        {
            TJob job = s_Binder.Create(animator, ref m_Data, this);
            job.jobWeight = new FloatProperty { source = () => m_Weight };
            return job;
        }

        public void DestroyJob(IAnimationJob job) { s_Binder.Destroy((TJob)job); }
        public void UpdateJob(IAnimationJob job) { s_Binder.Update((TJob)job, ref m_Data); }
    }

    [AttributeUsage(AttributeTargets.Field)] public sealed class NotKeyableAttribute : Attribute { }
    [AttributeUsage(AttributeTargets.Field)] public sealed class SyncSceneToStreamAttribute : Attribute { }
}
