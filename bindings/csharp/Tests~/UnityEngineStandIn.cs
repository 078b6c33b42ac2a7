// SPDX-License-Identifier: MIT OR Apache-2.0
// A minimal stand-in for the UnityEngine types the package's component uses,
// so that it compiles and runs on Mono here, without the editor. Not Unity's
// code: the same names, signatures and conventions (Quaternion(x, y, z, w),
// Hamilton products, a left-handed y-up frame is only a convention of the
// data), with Transform keeping world and local poses consistent through a
// parent chain (scale as Unity composes it where it is uniform), and an
// avatar's skeleton. Tests only: never part of the package.
using System;
using System.Collections.Generic;

namespace UnityEngine
{
    public struct Vector3
    {
        public float x, y, z;
        public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
        public static Vector3 zero { get { return new Vector3(0, 0, 0); } }
        public static Vector3 one { get { return new Vector3(1, 1, 1); } }
        public static Vector3 operator +(Vector3 a, Vector3 b) { return new Vector3(a.x + b.x, a.y + b.y, a.z + b.z); }
        public static Vector3 operator -(Vector3 a, Vector3 b) { return new Vector3(a.x - b.x, a.y - b.y, a.z - b.z); }
        public static Vector3 operator *(Vector3 a, float s) { return new Vector3(a.x * s, a.y * s, a.z * s); }
        public static Vector3 Scale(Vector3 a, Vector3 b) { return new Vector3(a.x * b.x, a.y * b.y, a.z * b.z); }
        internal static Vector3 Unscale(Vector3 a, Vector3 b) { return new Vector3(a.x / b.x, a.y / b.y, a.z / b.z); }
        public float magnitude { get { return (float)Math.Sqrt(x * x + y * y + z * z); } }
        public Vector3 normalized { get { float m = magnitude; return new Vector3(x / m, y / m, z / m); } }
        public static float Dot(Vector3 a, Vector3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
        public static Vector3 Cross(Vector3 a, Vector3 b)
        {
            return new Vector3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
        }
        public static float Angle(Vector3 a, Vector3 b)
        {
            double d = Dot(a.normalized, b.normalized);
            return (float)(Math.Acos(Math.Max(-1.0, Math.Min(1.0, d))) * 180.0 / Math.PI);
        }
    }

    public struct Quaternion
    {
        public float x, y, z, w;
        public Quaternion(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        public static Quaternion identity { get { return new Quaternion(0, 0, 0, 1); } }
        public static Quaternion operator *(Quaternion a, Quaternion b)
        {
            return new Quaternion(
                a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
                a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);
        }
        public static Vector3 operator *(Quaternion q, Vector3 v)
        {
            Quaternion p = q * new Quaternion(v.x, v.y, v.z, 0) * Inverse(q);
            return new Vector3(p.x, p.y, p.z);
        }
        public static Quaternion Inverse(Quaternion q) { return new Quaternion(-q.x, -q.y, -q.z, q.w); }
        public static float Dot(Quaternion a, Quaternion b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
        /// <summary>Degrees between two rotations.</summary>
        public static float Angle(Quaternion a, Quaternion b)
        {
            double d = Math.Min(1.0, Math.Abs((double)Dot(a, b)));
            return (float)(2.0 * Math.Acos(d) * 180.0 / Math.PI);
        }
        public static Quaternion AngleAxis(float angle, Vector3 axis)
        {
            Vector3 n = axis.normalized;
            double half = angle * Math.PI / 360.0;
            float s = (float)Math.Sin(half);
            return new Quaternion(n.x * s, n.y * s, n.z * s, (float)Math.Cos(half));
        }
        public static Quaternion FromToRotation(Vector3 from, Vector3 to)
        {
            Vector3 a = from.normalized, b = to.normalized;
            Vector3 c = Vector3.Cross(a, b);
            Quaternion q = new Quaternion(c.x, c.y, c.z, 1 + Vector3.Dot(a, b));
            float m = (float)Math.Sqrt(Dot(q, q));
            return new Quaternion(q.x / m, q.y / m, q.z / m, q.w / m);
        }
    }

    public class Object
    {
        string objectName = "";
        public virtual string name { get { return objectName; } set { objectName = value; } }
    }

    public class Component : Object
    {
        internal GameObject owner;
        /// <summary>Its GameObject's name, as Unity's components have.</summary>
        public override string name
        {
            get { return owner != null ? owner.name : base.name; }
            set { if (owner != null) owner.name = value; else base.name = value; }
        }
        public GameObject gameObject { get { return owner; } }
        public Transform transform { get { return owner.transform; } }
        public T GetComponent<T>() where T : Component { return owner.GetComponent<T>(); }
        /// <summary>This GameObject's, else the nearest ancestor's.</summary>
        public T GetComponentInParent<T>() where T : Component
        {
            for (Transform at = transform; at != null; at = at.parent)
            {
                T found = at.GetComponent<T>();
                if (found != null) return found;
            }
            return null;
        }
    }

    public class Behaviour : Component
    {
        public bool enabled = true;
    }

    public class MonoBehaviour : Behaviour { }

    public class GameObject : Object
    {
        readonly List<Component> components = new List<Component>();
        public Transform transform { get; private set; }
        public GameObject(string name)
        {
            this.name = name;
            transform = new Transform();
            transform.owner = this;
            components.Add(transform);
        }
        public T AddComponent<T>() where T : Component, new()
        {
            T component = new T();
            component.owner = this;
            components.Add(component);
            return component;
        }
        public T GetComponent<T>() where T : Component
        {
            foreach (Component c in components) if (c is T) return (T)c;
            return null;
        }
    }

    public class Transform : Component
    {
        Transform parentTransform;
        public Vector3 localPosition = Vector3.zero;
        public Quaternion localRotation = Quaternion.identity;
        public Vector3 localScale = Vector3.one;
        public Vector3 lossyScale
        {
            get { return parentTransform == null ? localScale : Vector3.Scale(parentTransform.lossyScale, localScale); }
        }

        public Transform parent
        {
            get { return parentTransform; }
            set { parentTransform = value; }
        }
        public Quaternion rotation
        {
            get { return parentTransform == null ? localRotation : parentTransform.rotation * localRotation; }
            set { localRotation = parentTransform == null ? value : Quaternion.Inverse(parentTransform.rotation) * value; }
        }
        public Vector3 position
        {
            get
            {
                return parentTransform == null ? localPosition
                    : parentTransform.position + parentTransform.rotation * Vector3.Scale(parentTransform.lossyScale, localPosition);
            }
            set
            {
                localPosition = parentTransform == null ? value
                    : Vector3.Unscale(Quaternion.Inverse(parentTransform.rotation) * (value - parentTransform.position), parentTransform.lossyScale);
            }
        }
        public Vector3 InverseTransformPoint(Vector3 point)
        {
            return Vector3.Unscale(Quaternion.Inverse(rotation) * (point - position), lossyScale);
        }
        /// <summary>Whether this transform is `parent` or below it.</summary>
        public bool IsChildOf(Transform parent)
        {
            for (Transform at = this; at != null; at = at.parentTransform) if (at == parent) return true;
            return false;
        }
    }

    public enum HumanBodyBones
    {
        Hips = 0, LeftUpperLeg = 1, RightUpperLeg = 2, LeftLowerLeg = 3, RightLowerLeg = 4, LeftFoot = 5,
        RightFoot = 6, Spine = 7, Chest = 8, Neck = 9, Head = 10, LeftShoulder = 11, RightShoulder = 12,
        LeftUpperArm = 13, RightUpperArm = 14, LeftLowerArm = 15, RightLowerArm = 16, LeftHand = 17,
        RightHand = 18, UpperChest = 54,
    }

    public struct SkeletonBone
    {
        public string name;
        public Vector3 position;
        public Quaternion rotation;
        public Vector3 scale;
    }

    public struct HumanDescription
    {
        public SkeletonBone[] skeleton;
    }

    public class Avatar : Object
    {
        public bool isValid { get { return true; } }
        public bool isHuman { get { return true; } }
        public HumanDescription humanDescription;
    }

    public class Animator : Behaviour
    {
        public Avatar avatar;
        public readonly Dictionary<HumanBodyBones, Transform> bones = new Dictionary<HumanBodyBones, Transform>();
        public bool isHuman { get { return bones.Count > 0; } }
        public Transform GetBoneTransform(HumanBodyBones humanBoneId)
        {
            Transform bone;
            return bones.TryGetValue(humanBoneId, out bone) ? bone : null;
        }
    }

    public static class Debug
    {
        public static readonly List<string> Warnings = new List<string>();
        public static void LogWarning(object message) { Warnings.Add(message.ToString()); }
    }

    [AttributeUsage(AttributeTargets.Field)] public sealed class TooltipAttribute : Attribute { public TooltipAttribute(string tooltip) { } }
    [AttributeUsage(AttributeTargets.Field)] public sealed class HeaderAttribute : Attribute { public HeaderAttribute(string header) { } }
    [AttributeUsage(AttributeTargets.Field)] public sealed class RangeAttribute : Attribute { public RangeAttribute(float min, float max) { } }
    [AttributeUsage(AttributeTargets.Field)] public sealed class SerializeField : Attribute { }
    [AttributeUsage(AttributeTargets.Method)] public sealed class ContextMenu : Attribute { public ContextMenu(string itemName) { } }
    [AttributeUsage(AttributeTargets.Class)] public sealed class DisallowMultipleComponent : Attribute { }
    [AttributeUsage(AttributeTargets.Class)] public sealed class DefaultExecutionOrder : Attribute { public DefaultExecutionOrder(int order) { } }
    [AttributeUsage(AttributeTargets.Class)] public sealed class AddComponentMenu : Attribute { public AddComponentMenu(string menuName) { } }
}
