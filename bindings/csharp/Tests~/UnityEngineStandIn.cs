// SPDX-License-Identifier: MIT OR Apache-2.0
// A minimal stand-in for the UnityEngine types the package's component uses,
// so that it compiles and runs on Mono here, without the editor. Not Unity's
// code: the same names, signatures and conventions (Quaternion(x, y, z, w),
// Hamilton products, a left-handed y-up frame is only a convention of the
// data), with Transform keeping world and local poses consistent through a
// parent chain (scale as Unity composes it where it is uniform), their
// matrices, and skinned meshes' bind poses. Tests only: never part of the
// package.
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

    public struct Vector4
    {
        public float x, y, z, w;
        public Vector4(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        public static implicit operator Vector3(Vector4 v) { return new Vector3(v.x, v.y, v.z); }
    }

    /// <summary>Column vectors, as Unity's: m[row, column], M * p transforms the point p.</summary>
    public struct Matrix4x4
    {
        float[] cells;
        float[] Cells { get { if (cells == null) { cells = new float[16]; cells[0] = cells[5] = cells[10] = cells[15] = 1; } return cells; } }
        public float this[int row, int column]
        {
            get { return Cells[row * 4 + column]; }
            set { float[] copy = (float[])Cells.Clone(); copy[row * 4 + column] = value; cells = copy; }
        }
        public static Matrix4x4 identity { get { return new Matrix4x4(); } }
        public static Matrix4x4 TRS(Vector3 position, Quaternion rotation, Vector3 scale)
        {
            var m = new Matrix4x4();
            Vector3[] axes = { rotation * new Vector3(scale.x, 0, 0), rotation * new Vector3(0, scale.y, 0), rotation * new Vector3(0, 0, scale.z), position };
            for (int column = 0; column < 4; column++)
            {
                m[0, column] = axes[column].x; m[1, column] = axes[column].y; m[2, column] = axes[column].z;
            }
            return m;
        }
        public static Matrix4x4 operator *(Matrix4x4 a, Matrix4x4 b)
        {
            var m = new Matrix4x4();
            for (int row = 0; row < 4; row++)
                for (int column = 0; column < 4; column++)
                {
                    double sum = 0;
                    for (int k = 0; k < 4; k++) sum += (double)a[row, k] * b[k, column];
                    m[row, column] = (float)sum;
                }
            return m;
        }
        /// <summary>By Gauss-Jordan elimination in double.</summary>
        public Matrix4x4 inverse
        {
            get
            {
                var work = new double[4, 8];
                for (int row = 0; row < 4; row++)
                    for (int column = 0; column < 4; column++)
                    {
                        work[row, column] = this[row, column];
                        work[row, column + 4] = row == column ? 1 : 0;
                    }
                for (int column = 0; column < 4; column++)
                {
                    int pivot = column;
                    for (int row = column + 1; row < 4; row++)
                        if (Math.Abs(work[row, column]) > Math.Abs(work[pivot, column])) pivot = row;
                    for (int k = 0; k < 8; k++) { double t = work[column, k]; work[column, k] = work[pivot, k]; work[pivot, k] = t; }
                    double divisor = work[column, column];
                    for (int k = 0; k < 8; k++) work[column, k] /= divisor;
                    for (int row = 0; row < 4; row++)
                    {
                        if (row == column) continue;
                        double factor = work[row, column];
                        for (int k = 0; k < 8; k++) work[row, k] -= factor * work[column, k];
                    }
                }
                var m = new Matrix4x4();
                for (int row = 0; row < 4; row++)
                    for (int column = 0; column < 4; column++) m[row, column] = (float)work[row, column + 4];
                return m;
            }
        }
        public Vector4 GetColumn(int column) { return new Vector4(this[0, column], this[1, column], this[2, column], this[3, column]); }
        public Vector3 MultiplyPoint3x4(Vector3 point)
        {
            return new Vector3(
                this[0, 0] * point.x + this[0, 1] * point.y + this[0, 2] * point.z + this[0, 3],
                this[1, 0] * point.x + this[1, 1] * point.y + this[1, 2] * point.z + this[1, 3],
                this[2, 0] * point.x + this[2, 1] * point.y + this[2, 2] * point.z + this[2, 3]);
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
        /// <summary>The rotation whose z axis is `forward` and whose y axis lies towards `upwards`.</summary>
        public static Quaternion LookRotation(Vector3 forward, Vector3 upwards)
        {
            Vector3 z = forward.normalized, x = Vector3.Cross(upwards, z).normalized, y = Vector3.Cross(z, x);
            // The rotation matrix's columns x, y, z as a quaternion (the largest of w, x, y, z first).
            double m00 = x.x, m11 = y.y, m22 = z.z, trace = m00 + m11 + m22;
            double qx, qy, qz, qw;
            if (trace > 0)
            {
                double r = Math.Sqrt(1 + trace) * 2;
                qw = r / 4; qx = (y.z - z.y) / r; qy = (z.x - x.z) / r; qz = (x.y - y.x) / r;
            }
            else if (m00 > m11 && m00 > m22)
            {
                double r = Math.Sqrt(1 + m00 - m11 - m22) * 2;
                qw = (y.z - z.y) / r; qx = r / 4; qy = (y.x + x.y) / r; qz = (z.x + x.z) / r;
            }
            else if (m11 > m22)
            {
                double r = Math.Sqrt(1 + m11 - m00 - m22) * 2;
                qw = (z.x - x.z) / r; qx = (y.x + x.y) / r; qy = r / 4; qz = (z.y + y.z) / r;
            }
            else
            {
                double r = Math.Sqrt(1 + m22 - m00 - m11) * 2;
                qw = (x.y - y.x) / r; qx = (z.x + x.z) / r; qy = (z.y + y.z) / r; qz = r / 4;
            }
            return new Quaternion((float)qx, (float)qy, (float)qz, (float)qw);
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
        /// <summary>This GameObject's and every descendant's, depth first.</summary>
        public T[] GetComponentsInChildren<T>(bool includeInactive) where T : Component
        {
            var found = new List<T>();
            var pending = new Stack<Transform>();
            pending.Push(transform);
            while (pending.Count > 0)
            {
                Transform at = pending.Pop();
                T component = at.GetComponent<T>();
                if (component != null) found.Add(component);
                for (int k = at.children.Count - 1; k >= 0; k--) pending.Push(at.children[k]);
            }
            return found.ToArray();
        }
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
        internal readonly List<Transform> children = new List<Transform>();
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
            set
            {
                if (parentTransform != null) parentTransform.children.Remove(this);
                parentTransform = value;
                if (value != null) value.children.Add(this);
            }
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
        public Matrix4x4 localToWorldMatrix { get { return Matrix4x4.TRS(position, rotation, lossyScale); } }
        public Matrix4x4 worldToLocalMatrix { get { return localToWorldMatrix.inverse; } }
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

    public class Mesh : Object
    {
        public Matrix4x4[] bindposes = new Matrix4x4[0];
    }

    public class SkinnedMeshRenderer : Behaviour
    {
        public Transform[] bones = new Transform[0];
        public Mesh sharedMesh;
    }

    public enum HumanBodyBones
    {
        Hips = 0, LeftUpperLeg = 1, RightUpperLeg = 2, LeftLowerLeg = 3, RightLowerLeg = 4, LeftFoot = 5,
        RightFoot = 6, Spine = 7, Chest = 8, Neck = 9, Head = 10, LeftShoulder = 11, RightShoulder = 12,
        LeftUpperArm = 13, RightUpperArm = 14, LeftLowerArm = 15, RightLowerArm = 16, LeftHand = 17,
        RightHand = 18, UpperChest = 54,
    }

    public class Animator : Behaviour
    {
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
